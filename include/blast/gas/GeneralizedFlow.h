#pragma once
// Steady adiabatic flow with area change and wall friction (the influence-coefficient form of
// paper Eq. 4 with q_w = 0; Shapiro, The Dynamics and Thermodynamics of Compressible Fluid Flow, ch. 8):
//   dM^2/dx = M^2 (1 + (g-1)/2 M^2) / (1 - M^2) * [ -2/A dA/dx + g M^2 f/D ]
// integrated along a duct whose area varies linearly from inlet to outlet, with an adaptive
// Runge-Kutta-Fehlberg 7(8) integrator (Boost odeint; fewer steps than 5(4) at tight
// tolerances). Reaching M = 1 before the outlet is choking, reported with its position.
#include "blast/gas/ConduitGeometry.h"

#include <optional>

namespace blast::gas {

struct GeneralizedFlowResult {
  double outletMach = 0.0;       // at the outlet, or 1 at the choking point
  bool choked = false;           // M reached 1 before the outlet
  double chokePosition = 0.0;    // m from the inlet where M reached 1 (the length if not choked)
  double pressureRatio = 1.0;    // P2/P1 = (A1 M1)/(A2 M2) sqrt(T2/T1) at the outlet (or choking point)
  double temperatureRatio = 1.0; // T2/T1, Eq. (37)
  // ln(M2^2 / (M1^2 (A1/A2)^2)): the compressible and friction part of the Mach change, kept
  // to full relative accuracy at small M (where it is O(M^2)).
  double logMachSquaredExcess = 0.0;
};

// inletMach > 0 and != 1 (either branch); relativeTolerance of the integrator on ln M^2.
[[nodiscard]] GeneralizedFlowResult integrateGeneralizedFlow(const ConduitGeometry &duct, double gamma,
                                                             double inletMach,
                                                             double relativeTolerance = 1e-11);

// The outlet's logMachSquaredExcess z and dz/d(M1^2), from the variational equation integrated
// alongside (for Newton solvers on M1); subsonic inflow only.
struct GeneralizedFlowSensitivity {
  double logMachSquaredExcess = 0.0;
  double excessSlope = 0.0; // dz / d(M1^2)
  bool choked = false;
};
[[nodiscard]] GeneralizedFlowSensitivity
integrateGeneralizedFlowSensitivity(const ConduitGeometry &duct, double gamma, double inletMach,
                                    double relativeTolerance = 1e-11);

// Inlet Mach number of the subsonic flow that is sonic exactly at the outlet, integrated backwards
// from the sonic outlet; nullopt when no such flow exists (the drive -2/A dA/dx + gamma f/D is not
// positive at the outlet, or the flow would pass M = 1 upstream first).
[[nodiscard]] std::optional<double> sonicOutletInletMach(const ConduitGeometry &duct, double gamma,
                                                         double relativeTolerance = 1e-11);

} // namespace blast::gas
