#include "blast/gas/ConduitSolver.h"

#include "ConduitDuct.h"
#include "FlowChecks.h"
#include "blast/gas/FannoFlow.h"
#include "blast/gas/GeneralizedFlow.h"
#include "blast/gas/IsentropicFlow.h"

#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>

namespace blast::gas {
namespace detail {
namespace {

// Inlet Mach numbers this close to 1 stand for sonic inflow (the generalized ODE is singular at 1;
// 1e-6 keeps 1 - M^2 above the integrator's sonic stop of 1e-7, and the continuation from there
// differs from the sonic one by O(1e-8)).
constexpr double nearSonic = 1e-6;
// TOMS 748 stops once the bracket on X1 is below ~2^-50 relative: X1 (and the flux) to ~1e-15.
constexpr int rootBits = 50;

// d ln(A/A*) / dX with X = M^2.
double logAreaRatioSlope(double machSquared, double gamma) {
  return (machSquared - 1.0) / (machSquared * (2.0 + (gamma - 1.0) * machSquared));
}

// (1/Phi) dPhi/dM1 for Phi = M (T/T0)^((g+1)/(2(g-1))).
double logFluxSlope(double mach, double gamma) {
  return (1.0 - mach * mach) / (mach * (1.0 + 0.5 * (gamma - 1.0) * mach * mach));
}

ConduitSolution noFlow() {
  ConduitSolution out;
  out.exitPressureRatio = 1.0;
  return out;
}

ConduitSolution finish(double massFlux, double slope, double backPressureRatio, double machIn,
                       double machOut) {
  ConduitSolution out;
  out.massFlux = massFlux;
  out.massFluxSlope = std::min(slope, 0.0);
  out.massFluxRootSlope = std::max(-2.0 * std::sqrt(1.0 - backPressureRatio) * slope, 0.0);
  out.machIn = machIn;
  out.machOut = machOut;
  out.choked = false;
  out.exitPressureRatio = backPressureRatio;
  return out;
}

ConduitSolution subsonicNozzle(const Duct &duct, double r) {
  const double gamma = duct.gamma;
  const double machOut = isentropic::machFromPressureRatio(r, gamma);
  const double exitSquared = machOut * machOut;
  // A1/A* = (A1/A2)(A2/A*): the chamber-to-exit expansion is isentropic.
  const double inletAreaRatio = std::max(isentropic::areaRatio(machOut, gamma) / duct.areaRatio, 1.0);
  const double machIn = isentropic::machFromAreaRatio(inletAreaRatio, gamma, Branch::subsonic);
  const double flux = isentropic::massFluxParameter(machIn, gamma);
  // dPhi = -Phi dln(A/A*)/dX2 dX2 with X2 = 2/(g-1) (r^(-(g-1)/g) - 1).
  const double exitSquaredSlope = -(2.0 / gamma) * std::pow(r, -(2.0 * gamma - 1.0) / gamma);
  const double slope = -flux * logAreaRatioSlope(exitSquared, gamma) * exitSquaredSlope;
  return finish(flux, slope, r, machIn, machOut);
}

// The inlet Mach number squared X1 of a subsonic duct as the sign change of a residual F(X1; r) on
// [0, X1_choke], with F(0) known in closed form and F(X1_choke) of the other sign: TOMS 748 keeps
// the root bracketed at every step, whatever the distance of Pb from P0 (Newton from an estimate
// wandered to the choked end for 1 - Pb/P0 < 1e-8). Both residuals are written to be nearly linear
// in X1 near 0, so the first secant steps already land next to the root.
template <class Residual>
double bracketInletMachSquared(const Residual &residual, double upper, double residualAtZero,
                               double residualAtUpper) {
  std::uintmax_t iterations = 100;
  const auto [low, high] =
      boost::math::tools::toms748_solve(residual, 0.0, upper, residualAtZero, residualAtUpper,
                                        boost::math::tools::eps_tolerance<double>(rootBits), iterations);
  return 0.5 * (low + high);
}

// The pieces of the exit state that mass conservation fixes at a given X1 and r, all with their
// O(1) parts cancelled so that X1 -> 0 keeps full relative accuracy.
struct ExitLogs {
  double fluxSquared;  // Q = (Phi A1 / (r A2))^2
  double massTerm;     // ln((1 + root)/2), root = sqrt(1 + 2 (g-1) Q)
  double massTermRate; // d massTerm / dQ
};
ExitLogs exitLogs(double machSquared, double r, double areaRatio, double gamma) {
  const double flux = isentropic::massFluxParameter(std::sqrt(machSquared), gamma);
  const ExitState exit = exitFromFlux(flux, r, areaRatio, gamma);
  const double root = std::sqrt(1.0 + 2.0 * (gamma - 1.0) * exit.fluxSquared);
  return {exit.fluxSquared, std::log1p((gamma - 1.0) * exit.fluxSquared / (1.0 + root)),
          (gamma - 1.0) / (root * (1.0 + root))};
}

// The Fanno residual F = gamma X1 [fL*/D(M1) - fL*/D(M2) - fL/D] (Eq. 28 closed by mass conservation
// at the exit pressure) with d = ln(X2/X1) kept exact:
//   F = -expm1(-d) + (g+1)/2 X1 [-d + log1p(k X1 expm1(d)/(1 + k X1))] - gamma fL/D X1,
//   d = -2e log1p(k X1) - 2 ln r - massTerm,  k = (g-1)/2, e = (g+1)/(2(g-1)).
// F(0) = 1 - r^2 > 0 and F ~ 1 - r^2 - gamma fL/D X1 at small X1.
struct FannoResidual {
  double value, dX, dr;
};
FannoResidual fannoResidual(double x, double r, double fld, double gamma, bool withPartials) {
  const double k = 0.5 * (gamma - 1.0);
  const double e = (gamma + 1.0) / (2.0 * (gamma - 1.0));
  const double g = 0.5 * (gamma + 1.0);
  const ExitLogs exit = exitLogs(x, r, 1.0, gamma);
  const double d = -2.0 * e * std::log1p(k * x) - 2.0 * std::log(r) - exit.massTerm;
  const double grow = std::expm1(d);
  const double w = k * x * grow / (1.0 + k * x);
  const double bracket = -d + std::log1p(w);
  FannoResidual out{-std::expm1(-d) + g * x * bracket - gamma * fld * x, 0.0, 0.0};
  if (withPartials) {
    const double dFdd = std::exp(-d) + g * x * (-1.0 + k * x * std::exp(d) / ((1.0 + k * x) * (1.0 + w)));
    const double dFdx =
        g * bracket + g * x * k * grow / ((1.0 + k * x) * (1.0 + k * x) * (1.0 + w)) - gamma * fld;
    // Q = X1 (1 + k X1)^(-2e) / r^2.
    const double dQdx = exit.fluxSquared * (1.0 / x - 2.0 * e * k / (1.0 + k * x));
    const double dddx = -2.0 * e * k / (1.0 + k * x) - exit.massTermRate * dQdx;
    const double dddr = -2.0 / r + exit.massTermRate * 2.0 * exit.fluxSquared / r;
    out.dX = dFdx + dFdd * dddx;
    out.dr = dFdd * dddr;
  }
  return out;
}

// The solution at the root X1 of a residual with partials dF/dX1 and dF/dr: the flux slope by
// implicit differentiation, dPhi/dr = Phi dlnPhi/dX1 dX1/dr.
ConduitSolution fromInletMachSquared(double x, double dX, double dr, double r, double exitSquared,
                                     double gamma) {
  const double machIn = std::sqrt(x);
  const double flux = isentropic::massFluxParameter(machIn, gamma);
  const double dXdr = -dr / dX;
  const double dLogFluxdX = 0.5 * logFluxSlope(machIn, gamma) / machIn;
  return finish(flux, flux * dLogFluxdX * dXdr, r, machIn, std::sqrt(exitSquared));
}

std::optional<ConduitSolution> subsonicFanno(const Duct &duct, const ConduitChoking &choking, double r) {
  const double gamma = duct.gamma;
  const double upper = choking.inletMach * choking.inletMach;
  const double fUpper = fannoResidual(upper, r, duct.fld, gamma, false).value;
  if (!(fUpper < 0.0)) {
    return std::nullopt; // r within round-off of r_choke: the choked state applies
  }
  const double x = bracketInletMachSquared(
      [&](double trial) { return fannoResidual(trial, r, duct.fld, gamma, false).value; }, upper, 1.0 - r * r,
      fUpper);
  const FannoResidual at = fannoResidual(x, r, duct.fld, gamma, true);
  const double flux = isentropic::massFluxParameter(std::sqrt(x), gamma);
  return fromInletMachSquared(x, at.dX, at.dr, r, exitFromFlux(flux, r, 1.0, gamma).machSquared, gamma);
}

std::optional<ConduitSolution> subsonicGeneral(const Duct &duct, const ConduitChoking &choking, double r) {
  const double gamma = duct.gamma;
  const double k = 0.5 * (gamma - 1.0);
  const double e = (gamma + 1.0) / (2.0 * (gamma - 1.0));
  // ln of the integrated exit Mach^2 minus ln of the one mass conservation needs at Pb, with the
  // O(1) parts (2 ln M1 and the area ratio) cancelled analytically so that small M1 keeps its digits:
  //   R = z + 2e ln(1 + k X1) + 2 ln r + ln((1 + root)/2),  root = sqrt(1 + 2 (g-1) Q);
  // R(0) = 2 ln r < 0, R ~ 2 ln r + O(X1).
  const double upper = choking.inletMach * choking.inletMach;
  const double fUpper = 2.0 * std::log(choking.exitMach) -
                        std::log(exitFromFlux(choking.massFlux, r, duct.areaRatio, gamma).machSquared);
  if (!(fUpper > 0.0)) {
    return std::nullopt;
  }
  const auto residual = [&](double x) {
    const GeneralizedFlowResult flow = integrateGeneralizedFlow(duct.geometry, gamma, std::sqrt(x));
    if (flow.choked) {
      return fUpper; // a flow that chokes lies above the root
    }
    return flow.logMachSquaredExcess + 2.0 * e * std::log1p(k * x) + 2.0 * std::log(r) +
           exitLogs(x, r, duct.areaRatio, gamma).massTerm;
  };
  const double x = bracketInletMachSquared(residual, upper, 2.0 * std::log(r), fUpper);
  // Partials at the root: dz/dX1 from the variational equation.
  const GeneralizedFlowSensitivity flow =
      integrateGeneralizedFlowSensitivity(duct.geometry, gamma, std::sqrt(x));
  const ExitLogs exit = exitLogs(x, r, duct.areaRatio, gamma);
  const double dQdx = exit.fluxSquared * (1.0 / x - 2.0 * e * k / (1.0 + k * x));
  const double dRdx = flow.excessSlope + 2.0 * e * k / (1.0 + k * x) + exit.massTermRate * dQdx;
  const double dRdr = 2.0 / r - exit.massTermRate * 2.0 * exit.fluxSquared / r;
  const double flux = isentropic::massFluxParameter(std::sqrt(x), gamma);
  return fromInletMachSquared(x, dRdx, dRdr, r, exitFromFlux(flux, r, duct.areaRatio, gamma).machSquared,
                              gamma);
}

} // namespace

Duct makeDuct(const ConduitGeometry &geometry, double gamma, FlowMode mode) {
  checkGamma(gamma);
  checkArgument(std::isfinite(geometry.inletArea) && geometry.inletArea >= 0.0,
                "conduit inlet area must be >= 0 (m^2)", geometry.inletArea);
  checkArgument(std::isfinite(geometry.outletArea) && geometry.outletArea >= 0.0,
                "conduit outlet area must be >= 0 (m^2)", geometry.outletArea);
  checkArgument(std::isfinite(geometry.length) && geometry.length >= 0.0, "conduit length must be >= 0 (m)",
                geometry.length);
  checkArgument(std::isfinite(geometry.darcyFriction) && geometry.darcyFriction >= 0.0,
                "conduit Darcy friction factor must be >= 0", geometry.darcyFriction);
  checkArgument(!(geometry.hydraulicDiameter < 0.0), "conduit hydraulic diameter must be >= 0 (m)",
                geometry.hydraulicDiameter);
  Duct duct;
  duct.gamma = gamma;
  duct.geometry = geometry;
  duct.closed = geometry.closed();
  if (duct.closed) {
    return duct;
  }
  if (mode == FlowMode::paper) {
    // Section 3.4 as printed: Eq. (28) with the conduit's f and the Fanno ratios (37)-(39)
    // carry the inlet state to the exit whatever the area change, i.e. a constant-area duct
    // of the inlet area (with f = 0, M2 = M1 and P2 = P1: an orifice of the inlet area).
    duct.geometry.outletArea = geometry.inletArea;
  }
  duct.fld = duct.geometry.frictionParameter();
  checkArgument(std::isfinite(duct.fld), "conduit friction parameter fL/D must be finite", duct.fld);
  duct.areaRatio = duct.geometry.outletArea / duct.geometry.inletArea;
  const bool constantArea = std::abs(duct.areaRatio - 1.0) <= 1e-12;
  if (constantArea) {
    duct.areaRatio = 1.0;
    duct.geometry.outletArea = duct.geometry.inletArea;
  }
  duct.kind = duct.fld == 0.0 ? DuctKind::nozzle : (constantArea ? DuctKind::fanno : DuctKind::general);
  return duct;
}

ExitState exitFromFlux(double massFlux, double r, double areaRatio, double gamma) {
  ExitState exit;
  if (!(r > 0.0)) {
    exit.machSquared = std::numeric_limits<double>::infinity();
    return exit;
  }
  // Phi A1 = r A2 M2 sqrt(1 + (g-1)/2 M2^2): a quadratic in X = M2^2, written without cancellation.
  const double q = massFlux / (r * areaRatio);
  exit.fluxSquared = q * q;
  const double root = std::sqrt(1.0 + 2.0 * (gamma - 1.0) * exit.fluxSquared);
  exit.machSquared = 2.0 * exit.fluxSquared / (1.0 + root);
  exit.slope = 1.0 / root;
  return exit;
}

ConduitChoking chokingOf(const Duct &duct) {
  ConduitChoking choking;
  const double gamma = duct.gamma;
  if (duct.closed) {
    choking.inletMach = 0.0;
    choking.massFlux = 0.0;
    choking.backPressureRatio = 1.0;
    choking.exitMach = 0.0;
    return choking;
  }
  switch (duct.kind) {
  case DuctKind::nozzle:
    if (duct.areaRatio <= 1.0) {
      // Converging: sonic at the exit.
      choking.inletMach = isentropic::machFromAreaRatio(1.0 / duct.areaRatio, gamma, Branch::subsonic);
      choking.exitMach = 1.0;
    } else {
      // Diverging: the inlet is the throat; the exit may be subsonic or supersonic.
      choking.inletMach = 1.0;
      choking.exitMach = isentropic::machFromAreaRatio(duct.areaRatio, gamma, Branch::subsonic);
      choking.supersonicExitMach = isentropic::machFromAreaRatio(duct.areaRatio, gamma, Branch::supersonic);
      choking.supersonicExitPressureRatio = isentropic::pressureRatio(choking.supersonicExitMach, gamma);
    }
    choking.backPressureRatio = isentropic::pressureRatio(choking.exitMach, gamma);
    break;
  case DuctKind::fanno:
    choking.inletMach = fanno::machFromFrictionParameter(duct.fld, gamma, Branch::subsonic);
    choking.exitMach = 1.0;
    choking.backPressureRatio =
        isentropic::pressureRatio(choking.inletMach, gamma) / fanno::pressureRatio(choking.inletMach, gamma);
    break;
  case DuctKind::general: {
    if (const auto sonicOutlet = sonicOutletInletMach(duct.geometry, gamma)) {
      // The usual case: choked with a sonic exit, found by one backward integration.
      choking.inletMach = *sonicOutlet;
      choking.exitMach = 1.0;
      const double inletFactor = 2.0 + (gamma - 1.0) * choking.inletMach * choking.inletMach;
      const double exitPressure = choking.inletMach / duct.areaRatio * std::sqrt(inletFactor / (gamma + 1.0));
      choking.backPressureRatio = isentropic::pressureRatio(choking.inletMach, gamma) * exitPressure;
      break;
    }
    const double top = 1.0 - nearSonic;
    const GeneralizedFlowResult topFlow = integrateGeneralizedFlow(duct.geometry, gamma, top);
    if (!topFlow.choked) {
      // The area increase outweighs friction near M = 1: the inlet is the sonic throat.
      choking.inletMach = 1.0;
      choking.exitMach = topFlow.outletMach;
      choking.backPressureRatio = isentropic::pressureRatio(top, gamma) * topFlow.pressureRatio;
      const double bottom = 1.0 + nearSonic;
      const GeneralizedFlowResult supersonic = integrateGeneralizedFlow(duct.geometry, gamma, bottom);
      if (!supersonic.choked) {
        choking.supersonicExitMach = supersonic.outletMach;
        choking.supersonicExitPressureRatio =
            isentropic::pressureRatio(bottom, gamma) * supersonic.pressureRatio;
      }
    } else {
      // Whether the flow from M1 reaches M = 1 is monotone in M1 (trajectories of a scalar ODE do
      // not cross): bisect on it. The root is not a sign change of a continuous function, so
      // toms748 does not apply.
      double lower = 0.0;
      double upper = top;
      GeneralizedFlowResult lowerFlow;
      bool haveLower = false;
      while (upper - lower > 1e-11 * upper) {
        const double middle = 0.5 * (lower + upper);
        const GeneralizedFlowResult flow = integrateGeneralizedFlow(duct.geometry, gamma, middle);
        if (flow.choked) {
          upper = middle;
        } else {
          lower = middle;
          lowerFlow = flow;
          haveLower = true;
        }
      }
      if (!haveLower) {
        lower = 0.5 * upper;
        lowerFlow = integrateGeneralizedFlow(duct.geometry, gamma, lower);
      }
      choking.inletMach = lower;
      choking.exitMach = lowerFlow.outletMach;
      choking.backPressureRatio = isentropic::pressureRatio(lower, gamma) * lowerFlow.pressureRatio;
    }
    break;
  }
  }
  choking.massFlux = isentropic::massFluxParameter(choking.inletMach, gamma);
  return choking;
}

ConduitSolution chokedSolution(const Duct &duct, const ConduitChoking &choking, double r) {
  ConduitSolution out;
  out.massFlux = choking.massFlux;
  out.choked = true;
  out.machIn = choking.inletMach;
  const bool supersonicBranch = choking.supersonicExitPressureRatio > 0.0;
  if (supersonicBranch) {
    // A normal shock standing at the exit plane raises the supersonic exit pressure to this.
    const double mach2 = choking.supersonicExitMach * choking.supersonicExitMach;
    const double shockAtExit =
        choking.supersonicExitPressureRatio * (1.0 + 2.0 * duct.gamma / (duct.gamma + 1.0) * (mach2 - 1.0));
    if (r < shockAtExit) {
      // Supersonic exit: under-expanded below the design pressure, over-expanded above it
      // (the shocks stand outside the conduit).
      out.machOut = choking.supersonicExitMach;
      out.exitPressureRatio = choking.supersonicExitPressureRatio;
      return out;
    }
  }
  if (choking.exitMach >= 1.0) {
    // Sonic exit: the jet expands outside the conduit.
    out.machOut = 1.0;
    out.exitPressureRatio = choking.backPressureRatio;
    return out;
  }
  // Sonic point upstream of the exit and a shock inside: the exit is subsonic at Pb, its Mach
  // number fixed by the choked flux at P = Pb (mass conservation, T0 constant).
  const ExitState exit = exitFromFlux(choking.massFlux, r, duct.areaRatio, duct.gamma);
  if (exit.machSquared < 1.0) {
    out.machOut = std::sqrt(exit.machSquared);
    out.exitPressureRatio = r;
  } else {
    // No supersonic branch was found (friction re-chokes it): report the sonic exit carrying the flux.
    out.machOut = 1.0;
    out.exitPressureRatio = choking.massFlux / (duct.areaRatio * std::sqrt(0.5 * (duct.gamma + 1.0)));
  }
  return out;
}

ConduitSolution solveWithChoking(const Duct &duct, const ConduitChoking &choking, double backPressureRatio) {
  if (std::isnan(backPressureRatio)) {
    throw SolverError("conduit: back pressure ratio Pb/P0 is NaN");
  }
  if (duct.closed || !(backPressureRatio < 1.0)) {
    return noFlow();
  }
  const double r = std::max(backPressureRatio, 0.0);
  if (r <= choking.backPressureRatio) {
    return chokedSolution(duct, choking, r);
  }
  std::optional<ConduitSolution> out;
  switch (duct.kind) {
  case DuctKind::nozzle:
    out = subsonicNozzle(duct, r);
    break;
  case DuctKind::fanno:
    out = subsonicFanno(duct, choking, r);
    break;
  case DuctKind::general:
    out = subsonicGeneral(duct, choking, r);
    break;
  }
  return out ? *out : chokedSolution(duct, choking, r);
}

} // namespace detail

ConduitChoking conduitChoking(const ConduitGeometry &geometry, double gamma, FlowMode mode) {
  return detail::chokingOf(detail::makeDuct(geometry, gamma, mode));
}

ConduitSolution solveConduit(const ConduitGeometry &geometry, double gamma, double backPressureRatio,
                             FlowMode mode) {
  const detail::Duct duct = detail::makeDuct(geometry, gamma, mode);
  if (duct.closed || !(backPressureRatio < 1.0)) {
    if (std::isnan(backPressureRatio)) {
      throw SolverError("conduit: back pressure ratio Pb/P0 is NaN");
    }
    return ConduitSolution{};
  }
  return detail::solveWithChoking(duct, detail::chokingOf(duct), backPressureRatio);
}

} // namespace blast::gas
