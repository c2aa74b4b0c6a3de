#pragma once
// A conduit whose Darcy friction factor follows the Reynolds number of its own flow (FrictionFactor.h):
// Re = mdot D / (A_mean mu) = Phi Re0 with Re0 = rho0 c0 D A_in / (A_mean mu(T0)), so the flux is
// the root of H(Phi) = ln Phi - ln Phi_c(Pb/P0; f(Phi Re0) L/D), where Phi_c is the conduit flux at a
// given friction factor (ConduitSolver.h). H rises strictly with ln Phi whenever
// d ln f / d ln Re >= -1 (laminar -1, turbulent > -1), so the root is unique; it is bracketed and
// found by TOMS 748. Near Pb = P0 the laminar law makes the flux linear in the pressure difference
// (Poiseuille), without the square-root singularity of a constant f.
#include "blast/gas/ConduitAtlas.h"
#include "blast/gas/ConduitGeometry.h"
#include "blast/gas/ConduitSolver.h"
#include "blast/gas/FrictionFactor.h"

namespace blast::gas {

struct ViscousConduitSolution {
  ConduitSolution flow;       // Phi and dPhi/d(Pb/P0) at fixed Re0 (friction change included)
  double reynolds = 0.0;      // Re of the flow
  double darcyFriction = 0.0; // f(Re)
  double scaleLogSlope = 0.0; // d ln Phi / d ln Re0 at fixed Pb/P0
};

// Re0 (1): Re per unit of Phi for an upstream chamber of rho0 c0 (kg/(m^2 s)) and viscosity mu (Pa s).
[[nodiscard]] double reynoldsScale(const ConduitGeometry &geometry, FlowMode mode, double densitySound,
                                   double viscosity);

// The flux with the friction factor of `law` (the geometry's darcyFriction when law is constant).
// With an atlas (of the same gamma and mode), ducts it serves take Phi_c from its shared tables
// (~4e-5 of the choked flux) instead of the ODE path. The root finder's probes of f(Re) keep
// entering new grid cells, each a node build, so this pays only when the calls revisit the same
// region of (fL/D, Pb/P0) many times (measured 1.5x faster than the ODE path on a sweep in Pb/P0).
[[nodiscard]] ViscousConduitSolution solveViscousConduit(const ConduitGeometry &geometry, double gamma,
                                                         double backPressureRatio, FlowMode mode,
                                                         const FrictionLaw &law, double reynoldsScale,
                                                         const ConduitAtlas *atlas = nullptr);

} // namespace blast::gas
