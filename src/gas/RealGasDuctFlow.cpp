#include "blast/gas/RealGasDuctFlow.h"

#include "blast/core/Error.h"

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace blast::gas {
namespace {

// Stop at 1 - V^2/c^2 below this, as the perfect-gas integrator does: the remaining distance to
// the sonic point is O(gap^2) of the length.
constexpr double sonicGap = 1e-7;

} // namespace

RealGasDuctFlow::RealGasDuctFlow(const EquationOfState &eos, const ConduitGeometry &geometry,
                                 double stagnationEnthalpy, double massFlow)
    : eos_(&eos), geometry_(geometry), stagnationEnthalpy_(stagnationEnthalpy), massFlow_(massFlow) {
  if (!(geometry.inletArea > 0.0 && geometry.outletArea > 0.0 && geometry.length >= 0.0)) {
    throw Error("real-gas duct flow needs positive areas and a length >= 0");
  }
}

RealGasDuctFlow::State RealGasDuctFlow::stateAt(double density, double position) const {
  const double length = geometry_.length;
  const double area =
      length > 0.0 ? geometry_.inletArea + (geometry_.outletArea - geometry_.inletArea) * (position / length)
                   : geometry_.inletArea;
  State s;
  s.density = density;
  s.velocity = massFlow_ / (density * area);
  // h = T k(rho) with k = Cv + (dP/dT)_rho / rho, independent of T for every EOS of the registry.
  const double k = eos_->specificHeatVolume() + eos_->pressureTemperatureDerivative(density, 1.0) / density;
  s.temperature = (stagnationEnthalpy_ - 0.5 * s.velocity * s.velocity) / k;
  if (!(s.temperature > 0.0)) {
    throw SolverError("real-gas duct flow: the kinetic energy exceeds the stagnation enthalpy");
  }
  s.pressure = eos_->pressure(density, s.temperature);
  s.soundSpeed = eos_->soundSpeed(density, s.temperature);
  return s;
}

RealGasDuctFlow::Outlet RealGasDuctFlow::integrate(double inletDensity, double relativeTolerance) const {
  const double length = geometry_.length;
  const double areaSlope = length > 0.0 ? (geometry_.outletArea - geometry_.inletArea) / length : 0.0;
  const double frictionPerDiameter = geometry_.frictionParameter() / (length > 0.0 ? length : 1.0);
  const double cv = eos_->specificHeatVolume();
  const double maxDensity = eos_->maxDensity();
  // The ODE of d ln(rho)/dx with y = ln(rho/rho1), y(0) = 0: its absolute error is the relative
  // error of rho and of P, however close P2 is to P1.
  using Vector = std::array<double, 1>;
  struct Point {
    double machSquared;
    bool valid;
  };
  const auto evaluate = [&](double y, double x, double &slope) -> Point {
    const double rho = inletDensity * std::exp(y);
    if (!(rho > 0.0 && rho < maxDensity)) {
      slope = 0.0;
      return {2.0, false}; // a trial stage far outside the flow (NaN fails too): reject it
    }
    const double area = geometry_.inletArea + areaSlope * x;
    const double velocity = massFlow_ / (rho * area);
    const double pressureSlope = eos_->pressureTemperatureDerivative(rho, 1.0); // P_T
    const double k = cv + pressureSlope / rho;                                  // h_T
    const double temperature = (stagnationEnthalpy_ - 0.5 * velocity * velocity) / k;
    if (!(temperature > 0.0) || !std::isfinite(temperature)) {
      slope = 0.0;
      return {2.0, false}; // a trial step far past the sonic point: reject it
    }
    const double c = eos_->soundSpeed(rho, temperature);
    const double v2 = velocity * velocity;
    const double kappa = rho - pressureSlope / k;
    slope = (kappa * v2 * areaSlope / area - 0.5 * frictionPerDiameter * rho * v2) / (kappa * (c * c - v2));
    return {v2 / (c * c), true};
  };
  const auto rhs = [&](const Vector &y, Vector &dydx, double x) { (void)evaluate(y[0], x, dydx[0]); };

  double slope = 0.0;
  const Point start = evaluate(0.0, 0.0, slope);
  bool choked = !start.valid || start.machSquared >= 1.0 - sonicGap;
  // y changes by O(M1^2) over the duct: an absolute tolerance of that scale keeps the pressure
  // drop, hence the flux near Pb = P0, to the relative tolerance.
  namespace odeint = boost::numeric::odeint;
  const double absoluteTolerance = relativeTolerance * std::clamp(start.machSquared, 1e-30, 1.0);
  auto stepper =
      odeint::make_controlled(absoluteTolerance, relativeTolerance, odeint::runge_kutta_fehlberg78<Vector>());
  Vector y{0.0};
  double x = 0.0;
  double step = length / 32.0;
  const double minimumStep = length * 1e-15;
  // Where a trial step was found past the sonic point: later steps stay within half the distance
  // to it, so the approach to M = 1 (1 - M^2 ~ sqrt(x* - x)) takes accepted steps, not repeated
  // rejections.
  double beyond = std::numeric_limits<double>::infinity();
  while (!choked && x < length) {
    step = std::min({step, length - x, 0.5 * (beyond - x)});
    Vector trial = y;
    double xTrial = x;
    double stepTrial = step;
    if (stepper.try_step(rhs, trial, xTrial, stepTrial) == odeint::fail) {
      step = stepTrial;
      if (step < minimumStep) {
        choked = true; // the step collapsed against the sonic singularity
      }
      continue;
    }
    const Point at = evaluate(trial[0], xTrial, slope);
    if (!at.valid || !std::isfinite(trial[0]) || at.machSquared > 1.0) {
      beyond = std::min(beyond, xTrial);
      step *= 0.5;
      if (step < minimumStep) {
        choked = true;
      }
      continue;
    }
    y = trial;
    x = xTrial;
    step = stepTrial;
    if (1.0 - at.machSquared < sonicGap) {
      choked = true;
    }
  }
  Outlet out;
  out.choked = choked;
  out.chokePosition = x;
  out.state = stateAt(inletDensity * std::exp(y[0]), x);
  return out;
}

} // namespace blast::gas
