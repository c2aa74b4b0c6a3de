#include "blast/gas/GeneralizedFlow.h"

#include "FlowChecks.h"

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace blast::gas {
namespace {

// Stop at |1 - M^2| below this: the remaining distance to the sonic point is then
// O(gap^2) of the length, far below the integrator's tolerance.
constexpr double sonicGap = 1e-7;

struct Trajectory {
  double endMachSquared = 0.0;
  bool sonic = false;
  double sonicPosition = 0.0;
  double excess = 0.0;      // z at the end
  double excessSlope = 0.0; // dz/d(M1^2) at the end (with the sensitivity equation only)
};

// Integrates the Mach number from areaStart to areaEnd over `length`; frictionPerDiameter is
// signed so that the same code integrates backwards. With Components = 2 it also integrates the
// variational equation for dz/d(M1^2).
template <std::size_t Components>
Trajectory integrateMachSquared(double areaStart, double areaEnd, double length, double frictionPerDiameter,
                                double gamma, double machSquaredStart, double relativeTolerance) {
  const double areaSlope = length > 0.0 ? (areaEnd - areaStart) / length : 0.0;
  const bool subsonic = machSquaredStart < 1.0;
  // z = ln M^2 - ln(M1^2 (A1/A)^2) removes the incompressible part of the area effect, so z is
  // O(M^2): at small M the compressible O(M^2) change (what sets 1 - P2/P0) stays resolved.
  const auto machSquaredAt = [&](double z, double x) {
    const double areaFraction = areaStart / (areaStart + areaSlope * x);
    return machSquaredStart * areaFraction * areaFraction * std::exp(z);
  };
  const double expansion = 0.5 * (gamma - 1.0);
  using State = std::array<double, Components>;
  const auto rhs = [&](const State &z, State &dzdx, double x) {
    const double machSquared = machSquaredAt(z[0], x);
    const double area = areaStart + areaSlope * x;
    const double singular = 1.0 / (1.0 - machSquared);
    const double frictionDrive = gamma * frictionPerDiameter;
    const double drive =
        -2.0 * areaSlope / area * (1.0 + expansion) + (1.0 + expansion * machSquared) * frictionDrive;
    dzdx[0] = machSquared * singular * drive;
    if constexpr (Components == 2) {
      // dz'/dX = drive/(1-X)^2 + X k gamma f/D/(1-X); X depends on z and on X1 = M1^2 (X/X1).
      const double slope = drive * singular * singular + machSquared * expansion * frictionDrive * singular;
      dzdx[1] = slope * machSquared * (z[1] + 1.0 / machSquaredStart);
    }
  };

  namespace odeint = boost::numeric::odeint;
  const double absoluteTolerance = relativeTolerance * std::min(machSquaredStart, 1.0);
  auto stepper =
      odeint::make_controlled(absoluteTolerance, relativeTolerance, odeint::runge_kutta_fehlberg78<State>());
  State y{};
  double x = 0.0;
  // At small M the right-hand side barely depends on z, and the 7(8) pair's error estimate,
  // blind to pure quadratures (it cancels for dz/dx = g(x)), lets the step grow to the whole
  // duct: z was off by 3e-7 relative at M1 = 1e-5 for a tolerance of 1e-11. The step is capped
  // where the 8th-order truncation error of a smooth integrand, ~(h/L)^8, meets the tolerance
  // (L/16 at 1e-11).
  const double maximumStep = length * std::min(1.0, 1.5 * std::pow(relativeTolerance, 0.125));
  double step = length / 32.0;
  bool sonic = false;
  const double minimumStep = length * 1e-15;
  double machSquared = machSquaredStart;
  while (x < length) {
    step = std::min(step, length - x);
    State trial = y;
    double xTrial = x;
    double stepTrial = step;
    if (stepper.try_step(rhs, trial, xTrial, stepTrial) == odeint::fail) {
      step = stepTrial;
      if (step < minimumStep) {
        sonic = true; // the step collapsed against the sonic singularity
        break;
      }
      continue;
    }
    const double trialMachSquared = machSquaredAt(trial[0], xTrial);
    const bool crossed =
        !std::isfinite(trialMachSquared) || (subsonic ? trialMachSquared > 1.0 : trialMachSquared < 1.0);
    if (crossed) {
      step *= 0.5;
      if (step < minimumStep) {
        sonic = true;
        break;
      }
      continue;
    }
    y = trial;
    x = xTrial;
    step = std::min(stepTrial, maximumStep);
    machSquared = trialMachSquared;
    if (std::abs(1.0 - machSquared) < sonicGap) {
      sonic = true; // at the end or before it
      break;
    }
  }
  Trajectory out;
  out.sonic = sonic;
  out.sonicPosition = sonic ? x : length;
  out.endMachSquared = sonic ? 1.0 : machSquared;
  out.excess = y[0];
  if constexpr (Components == 2) {
    out.excessSlope = y[1];
  }
  return out;
}

void checkDuct(const ConduitGeometry &duct, double gamma, double relativeTolerance) {
  detail::checkGamma(gamma);
  detail::checkArgument(duct.inletArea > 0.0 && duct.outletArea > 0.0 && std::isfinite(duct.inletArea) &&
                            std::isfinite(duct.outletArea),
                        "duct areas must be positive and finite (m^2)",
                        std::min(duct.inletArea, duct.outletArea));
  detail::checkArgument(duct.length >= 0.0 && std::isfinite(duct.length), "duct length must be >= 0 (m)",
                        duct.length);
  detail::checkArgument(duct.darcyFriction >= 0.0 && std::isfinite(duct.darcyFriction),
                        "Darcy friction factor must be >= 0", duct.darcyFriction);
  detail::checkArgument(relativeTolerance > 0.0, "integrator tolerance must be positive", relativeTolerance);
}

double frictionPerDiameterOf(const ConduitGeometry &duct) {
  const double value = duct.darcyFriction > 0.0 ? duct.darcyFriction / duct.hydraulicDiameter : 0.0;
  detail::checkArgument(std::isfinite(value), "friction needs a positive hydraulic diameter (m)",
                        duct.hydraulicDiameter);
  return value;
}

} // namespace

GeneralizedFlowResult integrateGeneralizedFlow(const ConduitGeometry &duct, double gamma, double inletMach,
                                               double relativeTolerance) {
  checkDuct(duct, gamma, relativeTolerance);
  detail::checkArgument(inletMach > 0.0 && std::isfinite(inletMach) && inletMach != 1.0,
                        "inlet Mach number must be > 0, finite and not 1 (sonic inflow is singular)",
                        inletMach);
  const double length = duct.length;
  const double areaSlope = length > 0.0 ? (duct.outletArea - duct.inletArea) / length : 0.0;
  const Trajectory path =
      integrateMachSquared<1>(duct.inletArea, duct.outletArea, length, frictionPerDiameterOf(duct), gamma,
                              inletMach * inletMach, relativeTolerance);
  const bool choked = path.sonic;
  const double x = path.sonicPosition;

  GeneralizedFlowResult result;
  result.choked = choked;
  result.chokePosition = choked ? x : length;
  result.outletMach = choked ? 1.0 : std::sqrt(path.endMachSquared);
  result.logMachSquaredExcess = path.excess;
  const double endArea = duct.inletArea + areaSlope * result.chokePosition;
  const double inletFactor = 2.0 + (gamma - 1.0) * inletMach * inletMach;
  const double outletFactor = 2.0 + (gamma - 1.0) * result.outletMach * result.outletMach;
  result.temperatureRatio = inletFactor / outletFactor; // Eq. (37)
  result.pressureRatio =
      (duct.inletArea * inletMach) / (endArea * result.outletMach) * std::sqrt(result.temperatureRatio);
  return result;
}

} // namespace blast::gas

namespace blast::gas {

std::optional<double> sonicOutletInletMach(const ConduitGeometry &duct, double gamma,
                                           double relativeTolerance) {
  checkDuct(duct, gamma, relativeTolerance);
  const double frictionPerDiameter = frictionPerDiameterOf(duct);
  const double length = duct.length;
  if (!(length > 0.0)) {
    return std::nullopt;
  }
  const double areaSlope = (duct.outletArea - duct.inletArea) / length;
  // A subsonic flow reaches M = 1 at the outlet only if the drive there is positive.
  const double drive = -2.0 * areaSlope / duct.outletArea + gamma * frictionPerDiameter;
  if (!(drive > 0.0)) {
    return std::nullopt;
  }
  // Near the sonic outlet (1 - M^2)^2 = (gamma + 1) drive (L - x): start there a tiny distance
  // upstream, then integrate backwards (reversed duct, friction sign flipped).
  const double offset = 1e-10 * length;
  const double gap = std::sqrt((gamma + 1.0) * drive * offset);
  if (!(gap < 0.5)) {
    return std::nullopt;
  }
  const double startArea = duct.outletArea - areaSlope * offset;
  const Trajectory back = integrateMachSquared<1>(startArea, duct.inletArea, length - offset,
                                                  -frictionPerDiameter, gamma, 1.0 - gap, relativeTolerance);
  if (back.sonic) {
    return std::nullopt; // the flow would be sonic inside the duct first
  }
  return std::sqrt(back.endMachSquared);
}

} // namespace blast::gas

namespace blast::gas {

GeneralizedFlowSensitivity integrateGeneralizedFlowSensitivity(const ConduitGeometry &duct, double gamma,
                                                               double inletMach, double relativeTolerance) {
  checkDuct(duct, gamma, relativeTolerance);
  detail::checkArgument(inletMach > 0.0 && inletMach < 1.0, "inlet Mach number must be in (0, 1)", inletMach);
  const Trajectory path =
      integrateMachSquared<2>(duct.inletArea, duct.outletArea, duct.length, frictionPerDiameterOf(duct),
                              gamma, inletMach * inletMach, relativeTolerance);
  return {path.excess, path.excessSlope, path.sonic};
}

} // namespace blast::gas
