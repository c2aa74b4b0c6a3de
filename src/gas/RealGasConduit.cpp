#include "blast/gas/RealGasConduit.h"

#include "blast/core/Error.h"
#include "blast/gas/RealGasDuctFlow.h"

#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace blast::gas {
namespace {

// Inlet densities to 2^-48 relative: the flux is then exact to ~1e-14, below the integrator's 1e-11.
constexpr int rootBits = 48;

template <class Residual>
std::pair<double, double> bracket(const Residual &residual, double lower, double upper) {
  boost::math::tools::eps_tolerance<double> tolerance(rootBits);
  std::uintmax_t iterations = 200;
  return boost::math::tools::toms748_solve(residual, lower, upper, tolerance, iterations);
}

ConduitSolution finish(double massFlux, double slope, double r, double machIn, double machOut) {
  ConduitSolution out;
  out.massFlux = massFlux;
  out.massFluxSlope = std::min(slope, 0.0);
  out.massFluxRootSlope = std::max(-2.0 * std::sqrt(1.0 - r) * slope, 0.0);
  out.machIn = machIn;
  out.machOut = machOut;
  out.choked = false;
  out.exitPressureRatio = r;
  return out;
}

} // namespace

RealGasConduit::RealGasConduit(const ConduitGeometry &geometry, const EquationOfState &eos, double density0,
                               double temperature0, FlowMode mode)
    : eos_(&eos), geometry_(geometry), isentrope_(eos, density0, temperature0) {
  closed_ = geometry.closed();
  if (closed_) {
    choking_.inletMach = 0.0;
    choking_.massFlux = 0.0;
    choking_.backPressureRatio = 1.0;
    choking_.exitMach = 0.0;
    return;
  }
  if (mode == FlowMode::paper) {
    geometry_.outletArea = geometry_.inletArea; // as the perfect-gas solver's paper mode
  }
  friction_ = geometry_.frictionParameter() > 0.0;
  areaRatio_ = geometry_.outletArea / geometry_.inletArea;
  if (std::abs(areaRatio_ - 1.0) <= 1e-12) {
    areaRatio_ = 1.0;
    geometry_.outletArea = geometry_.inletArea;
  }
  const double reference = isentrope_.referenceMassFlux();
  const double p0 = isentrope_.stagnation().pressure;
  const RealGasIsentrope::State &sonic = isentrope_.sonic();
  if (!friction_) {
    if (areaRatio_ <= 1.0) {
      // Converging: sonic at the exit.
      choking_.massFlux = areaRatio_ * sonic.massFlux / reference;
      choking_.inletMach = areaRatio_ == 1.0
                               ? 1.0
                               : isentrope_.atMassFlux(areaRatio_ * sonic.massFlux, Branch::subsonic).mach();
      choking_.exitMach = 1.0;
      choking_.backPressureRatio = sonic.pressure / p0;
    } else {
      // Diverging: the inlet is the throat.
      choking_.massFlux = sonic.massFlux / reference;
      choking_.inletMach = 1.0;
      const auto subsonicExit = isentrope_.atMassFlux(sonic.massFlux / areaRatio_, Branch::subsonic);
      const auto supersonicExit = isentrope_.atMassFlux(sonic.massFlux / areaRatio_, Branch::supersonic);
      choking_.exitMach = subsonicExit.mach();
      choking_.backPressureRatio = subsonicExit.pressure / p0;
      choking_.supersonicExitMach = supersonicExit.mach();
      choking_.supersonicExitPressureRatio = supersonicExit.pressure / p0;
    }
    return;
  }
  // With friction the largest flux is the one whose flow just reaches c at the outlet (or at an
  // interior sonic point): the choking margin changes sign there, -1 at a sonic inlet, +1 at rest.
  // Unchoked, 1 - M^2 at the outlet goes as the square root of the length still to the sonic
  // point, choked the margin as that length itself: squared, both sides are about linear in the
  // inlet density, and the root is found in ~17 integrations instead of ~40 (bisection's pace).
  const auto [lower, upper] = bracket(
      [&](double rho) {
        const double margin = ductExit(rho).chokingMargin;
        return margin > 0.0 ? margin * margin : margin;
      },
      sonic.density, density0);
  (void)lower;
  chokingInletDensity_ = upper; // the unchoked side
  const DuctExit exit = ductExit(upper);
  choking_.inletMach = exit.inletMach;
  choking_.massFlux = exit.massFlux / reference;
  choking_.exitMach = exit.mach;
  choking_.backPressureRatio = exit.pressure / p0;
}

RealGasConduit::DuctExit RealGasConduit::ductExit(double inletDensity) const {
  const RealGasIsentrope::State &rest = isentrope_.stagnation();
  DuctExit out;
  if (!(inletDensity < rest.density)) {
    out.pressure = rest.pressure;
    out.chokingMargin = 1.0;
    return out;
  }
  const RealGasIsentrope::State inlet = isentrope_.at(inletDensity);
  out.inletMach = inlet.mach();
  out.massFlux = inlet.massFlux;
  const RealGasDuctFlow flow(*eos_, geometry_, rest.enthalpy, inlet.massFlux * geometry_.inletArea);
  const RealGasDuctFlow::Outlet outlet = flow.integrate(inletDensity);
  out.pressure = outlet.state.pressure;
  out.mach = outlet.state.velocity / outlet.state.soundSpeed;
  out.chokingMargin = outlet.choked ? -(geometry_.length - outlet.chokePosition) / geometry_.length
                                    : 1.0 - out.mach * out.mach;
  return out;
}

ConduitSolution RealGasConduit::solveNozzle(double r) const {
  const double p0 = isentrope_.stagnation().pressure;
  const double reference = isentrope_.referenceMassFlux();
  const RealGasIsentrope::State exit = isentrope_.atPressure(r * p0);
  const double flux = areaRatio_ * exit.massFlux / reference;
  const double slope = areaRatio_ * p0 / reference * RealGasIsentrope::massFluxPressureSlope(exit);
  const double machIn = areaRatio_ == 1.0
                            ? exit.mach()
                            : isentrope_.atMassFlux(areaRatio_ * exit.massFlux, Branch::subsonic).mach();
  return finish(flux, slope, r, machIn, exit.mach());
}

ConduitSolution RealGasConduit::solveDuct(double r) const {
  const RealGasIsentrope::State &rest = isentrope_.stagnation();
  const double target = r * rest.pressure;
  const auto residual = [&](double rho) { return ductExit(rho).pressure - target; };
  // Negative at the choking inlet density (its exit pressure is the choking one, below Pb) and
  // P0 - Pb > 0 at rest: both known, which spares the slow integration next to the sonic point.
  const double atChoking = choking_.backPressureRatio * rest.pressure - target;
  if (!(atChoking < 0.0)) {
    return chokedSolution(r); // r within round-off of the choking ratio
  }
  boost::math::tools::eps_tolerance<double> tolerance(rootBits);
  std::uintmax_t iterations = 200;
  const auto [lower, upper] = boost::math::tools::toms748_solve(
      residual, chokingInletDensity_, rest.density, atChoking, rest.pressure - target, tolerance, iterations);
  const double rho1 = 0.5 * (lower + upper);
  const DuctExit exit = ductExit(rho1);
  const double reference = isentrope_.referenceMassFlux();
  const double flux = exit.massFlux / reference;
  if (rest.density - rho1 < 1e-6 * rest.density) {
    // Within 1e-6 of rest Phi = K sqrt(1 - r) (1 + O(1 - r)): its slope, where a difference in rho1
    // would have no digits left.
    return finish(flux, -0.5 * flux / (1.0 - r), r, exit.inletMach, exit.mach);
  }
  // dPhi/dr = (P0/G_ref) (dG1/drho1) / (dP2/drho1): dG1/drho1 on the isentrope, dP2/drho1 by a
  // central difference whose step (1e-3 of the distance to either end) keeps it inside the
  // subsonic range; its truncation error is ~1e-6 relative.
  const double step = 1e-3 * std::min(rest.density - rho1, rho1 - chokingInletDensity_);
  const double exitSlope = (ductExit(rho1 + step).pressure - ductExit(rho1 - step).pressure) / (2.0 * step);
  const RealGasIsentrope::State inlet = isentrope_.at(rho1);
  const double fluxSlope =
      (inlet.velocity * inlet.velocity - inlet.soundSpeed * inlet.soundSpeed) / inlet.velocity;
  return finish(flux, rest.pressure / reference * fluxSlope / exitSlope, r, exit.inletMach, exit.mach);
}

ConduitSolution RealGasConduit::chokedSolution(double r) const {
  ConduitSolution out;
  out.massFlux = choking_.massFlux;
  out.choked = true;
  out.machIn = choking_.inletMach;
  if (choking_.supersonicExitPressureRatio > 0.0 && r <= choking_.supersonicExitPressureRatio) {
    out.machOut = choking_.supersonicExitMach;
    out.exitPressureRatio = choking_.supersonicExitPressureRatio;
  } else {
    out.machOut = choking_.exitMach;
    out.exitPressureRatio = choking_.backPressureRatio;
  }
  return out;
}

ConduitSolution RealGasConduit::solve(double backPressureRatio) const {
  if (std::isnan(backPressureRatio)) {
    throw SolverError("conduit: back pressure ratio Pb/P0 is NaN");
  }
  if (closed_ || !(backPressureRatio < 1.0)) {
    return ConduitSolution{};
  }
  const double r = std::max(backPressureRatio, 0.0);
  if (r <= choking_.backPressureRatio) {
    return chokedSolution(r);
  }
  return friction_ ? solveDuct(r) : solveNozzle(r);
}

ConduitSolution solveRealGasConduit(const ConduitGeometry &geometry, const EquationOfState &eos,
                                    double density0, double temperature0, double backPressureRatio,
                                    FlowMode mode) {
  return RealGasConduit(geometry, eos, density0, temperature0, mode).solve(backPressureRatio);
}

} // namespace blast::gas
