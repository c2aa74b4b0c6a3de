#include "blast/gas/FannoFlow.h"

#include "FlowChecks.h"
#include "blast/core/NumberText.h"

#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

namespace blast::gas::fanno {
namespace {

// Newton stops once a step is below 2^-40 relative; converging quadratically, the result is then
// accurate to round-off.
constexpr int newtonBits = 40;

void checkMach(double mach) {
  detail::checkArgument(mach > 0.0 && std::isfinite(mach), "Mach number must be > 0 and finite", mach);
}

double stagnationTemperatureFactor(double mach, double gamma) {
  return 2.0 + (gamma - 1.0) * mach * mach;
}

} // namespace

// Eq. (28) with point 2 sonic.
double frictionParameter(double mach, double gamma) {
  detail::checkGamma(gamma);
  checkMach(mach);
  const double m2 = mach * mach;
  return (1.0 - m2) / (gamma * m2) +
         (gamma + 1.0) / (2.0 * gamma) *
             std::log((gamma + 1.0) * m2 / stagnationTemperatureFactor(mach, gamma));
}

double maxSupersonicFrictionParameter(double gamma) {
  detail::checkGamma(gamma);
  return -1.0 / gamma + (gamma + 1.0) / (2.0 * gamma) * std::log((gamma + 1.0) / (gamma - 1.0));
}

double temperatureRatio(double mach, double gamma) {
  detail::checkGamma(gamma);
  checkMach(mach);
  return (gamma + 1.0) / stagnationTemperatureFactor(mach, gamma);
}

double pressureRatio(double mach, double gamma) {
  return std::sqrt(temperatureRatio(mach, gamma)) / mach;
}

double densityRatio(double mach, double gamma) {
  return 1.0 / (mach * std::sqrt(temperatureRatio(mach, gamma)));
}

double stagnationPressureRatio(double mach, double gamma) {
  return std::pow(1.0 / temperatureRatio(mach, gamma), (gamma + 1.0) / (2.0 * (gamma - 1.0))) / mach;
}

double machFromFrictionParameter(double fld, double gamma, Branch branch) {
  detail::checkGamma(gamma);
  detail::checkArgument(fld >= 0.0 && std::isfinite(fld), "friction parameter fL*/D must be >= 0 and finite",
                        fld);
  if (fld == 0.0) {
    return 1.0;
  }
  const auto residual = [&](double mach) { return frictionParameter(mach, gamma) - fld; };
  // Bracketed Newton with the exact slope of Eq. (27): d(fL*/D)/dM = -4 (1 - M^2) / (gamma M^3 (2 + (gamma-1)
  // M^2)).
  const auto withSlope = [&](double mach) {
    const double x = mach * mach;
    return std::make_pair(residual(mach),
                          -4.0 * (1.0 - x) / (gamma * x * mach * stagnationTemperatureFactor(mach, gamma)));
  };
  // Near M = 1, fL*/D ~ 4/(gamma (gamma+1)) (M-1)^2.
  const double sonicOffset = std::sqrt(0.25 * gamma * (gamma + 1.0) * fld);
  double lower = 1.0;
  double upper = 1.0;
  double guess = 1.0;
  if (branch == Branch::subsonic) {
    // fL*/D < 1/(gamma M^2) at small M.
    lower = std::min(0.5, 0.5 / std::sqrt(gamma * (fld + 1.0)));
    while (residual(lower) <= 0.0) {
      lower *= 0.5;
    }
    guess = std::max(1.0 - sonicOffset, 0.9 / std::sqrt(gamma * fld + 1.0));
  } else {
    const double limit = maxSupersonicFrictionParameter(gamma);
    detail::checkArgument(fld < limit,
                          "supersonic Fanno flow needs fL*/D below its limit " + numberText(limit), fld);
    upper = 2.0;
    while (residual(upper) <= 0.0) {
      detail::checkArgument(upper < 1e150, "fL*/D too close to its supersonic limit", fld);
      upper *= 2.0;
    }
    guess = 1.0 + sonicOffset;
  }
  guess = std::clamp(guess, lower + 0.01 * (upper - lower), upper - 0.01 * (upper - lower));
  std::uintmax_t iterations = 100;
  return boost::math::tools::newton_raphson_iterate(withSlope, guess, lower, upper, newtonBits, iterations);
}

// Eq. (28): fL/D = fL*/D(M1) - fL*/D(M2).
Outlet outletMach(double inletMach, double fld, double gamma) {
  detail::checkGamma(gamma);
  checkMach(inletMach);
  detail::checkArgument(fld >= 0.0 && std::isfinite(fld), "friction parameter fL/D must be >= 0 and finite",
                        fld);
  if (fld == 0.0) {
    return {inletMach, false};
  }
  const double inletFld = frictionParameter(inletMach, gamma);
  if (fld > inletFld) {
    return {1.0, true};
  }
  const Branch branch = inletMach < 1.0 ? Branch::subsonic : Branch::supersonic;
  return {machFromFrictionParameter(inletFld - fld, gamma, branch), false};
}

} // namespace blast::gas::fanno
