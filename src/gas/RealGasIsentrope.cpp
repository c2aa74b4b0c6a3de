#include "blast/gas/RealGasIsentrope.h"

#include "blast/core/Error.h"

#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace blast::gas {
namespace {

// Roots to 2^-50 relative: the densities are then exact to a few ulps, far below the 1e-6 the
// flux tables need.
constexpr int rootBits = 50;

template <class Residual> double bracketedRoot(const Residual &residual, double lower, double upper) {
  boost::math::tools::eps_tolerance<double> tolerance(rootBits);
  std::uintmax_t iterations = 200;
  const auto [a, b] = boost::math::tools::toms748_solve(residual, lower, upper, tolerance, iterations);
  return 0.5 * (a + b);
}

// Halves `lower` until the residual changes sign against its value at the upper end (which is
// negative): the low-density end of the isentrope, where T -> 0 for every EOS of the registry.
template <class Residual> double lowerBracket(const Residual &residual, double start, const char *what) {
  double lower = start;
  for (int i = 0; i < 200; ++i) {
    if (residual(lower) > 0.0) {
      return lower;
    }
    lower *= 0.5;
  }
  throw SolverError(std::string("real-gas isentrope: no ") + what + " found down to zero density");
}

} // namespace

RealGasIsentrope::RealGasIsentrope(const EquationOfState &eos, double density0, double temperature0)
    : eos_(&eos) {
  stagnation_.density = density0;
  stagnation_.temperature = temperature0;
  stagnation_.pressure = eos.pressure(density0, temperature0); // checks the state
  stagnation_.enthalpy = eos.internalEnergy(density0, temperature0) + stagnation_.pressure / density0;
  stagnation_.soundSpeed = eos.soundSpeed(density0, temperature0);
  referenceMassFlux_ = density0 * std::sqrt(eos.gamma() * eos.gasConstant() * temperature0);
  // Sonic where V^2 - c^2 = 2 (h0 - h) - c^2 changes sign: -c0^2 at rho0, 2 h0 > 0 as rho -> 0.
  const auto excess = [&](double rho) {
    const State s = at(rho);
    return s.velocity * s.velocity - s.soundSpeed * s.soundSpeed;
  };
  const double lower = lowerBracket(excess, 0.5 * density0, "sonic point");
  sonic_ = at(bracketedRoot(excess, lower, density0));
}

RealGasIsentrope::State RealGasIsentrope::at(double density) const {
  State s;
  s.density = density;
  s.temperature = eos_->isentropeTemperature(stagnation_.density, stagnation_.temperature, density);
  s.pressure = eos_->pressure(density, s.temperature);
  s.enthalpy = eos_->internalEnergy(density, s.temperature) + s.pressure / density;
  s.soundSpeed = eos_->soundSpeed(density, s.temperature);
  // h < h0 below rho0 (dh = dP/rho > 0); round-off next to rho0 must not give a negative V^2.
  s.velocity = std::sqrt(std::max(2.0 * (stagnation_.enthalpy - s.enthalpy), 0.0));
  s.massFlux = density * s.velocity;
  return s;
}

RealGasIsentrope::State RealGasIsentrope::atPressure(double pressure) const {
  if (!(pressure < stagnation_.pressure)) {
    return stagnation_;
  }
  if (!(pressure > sonic_.pressure)) {
    return sonic_;
  }
  // P increases with rho along the isentrope (dP/drho = c^2).
  const double rho =
      bracketedRoot([&](double r) { return at(r).pressure - pressure; }, sonic_.density, stagnation_.density);
  return at(rho);
}

RealGasIsentrope::State RealGasIsentrope::atMassFlux(double massFlux, Branch branch) const {
  if (!(massFlux < sonic_.massFlux)) {
    return sonic_;
  }
  if (branch == Branch::subsonic) {
    if (!(massFlux > 0.0)) {
      return stagnation_;
    }
    // G rises from 0 at rho0 to G* at the sonic density.
    return at(bracketedRoot([&](double r) { return massFlux - at(r).massFlux; }, sonic_.density,
                            stagnation_.density));
  }
  const auto deficit = [&](double r) { return massFlux - at(r).massFlux; };
  const double lower = lowerBracket(deficit, 0.5 * sonic_.density, "supersonic state");
  return at(bracketedRoot(deficit, lower, sonic_.density));
}

double RealGasIsentrope::massFluxPressureSlope(const State &state) {
  const double c2 = state.soundSpeed * state.soundSpeed;
  return (state.velocity * state.velocity - c2) / (state.velocity * c2);
}

} // namespace blast::gas
