#pragma once
// Steady adiabatic flow of a real gas along a duct with wall friction (Darcy f, Eq. 21, wetted
// perimeter 4A/D, Eq. 22) and a linear area change: the 1D equations of Section 3 with the EOS
// instead of the perfect-gas closed forms (Fanno Eq. 27-28, the influence-coefficient ODE):
//   rho V A = mdot,   h(rho, T) + V^2/2 = h0,   dP + rho V dV = -f rho V^2 / (2 D) dx.
// With dP = P_rho drho + P_T dT and dh = h_rho drho + h_T dT these give
//   d ln(rho)/dx = [K V^2 A'/A - f rho V^2/(2 D)] / (K (c^2 - V^2)),   K = rho - P_T / h_T,
// singular where V reaches the EOS's sound speed c (K (c^2 - V^2)/rho = P_rho - P_T h_rho/h_T - K V^2/rho).
// For a perfect gas K = rho/gamma and this is the influence-coefficient equation of GeneralizedFlow.h.
// T follows from the energy equation: every EOS of the registry has h = T k(rho) (u = Cv T, P
// linear in T), so T = (h0 - V^2/2) / k(rho).
#include "blast/gas/ConduitGeometry.h"
#include "blast/gas/EquationOfState.h"

namespace blast::gas {

class RealGasDuctFlow {
public:
  struct State {
    double density = 0.0;     // kg/m^3
    double temperature = 0.0; // K
    double pressure = 0.0;    // Pa
    double velocity = 0.0;    // m/s
    double soundSpeed = 0.0;  // m/s
  };
  struct Outlet {
    State state;                // at the outlet, or at the sonic point when choked
    bool choked = false;        // V reached c before the outlet
    double chokePosition = 0.0; // m from the inlet (the length when not choked)
  };

  // A flow of stagnation enthalpy h0 (J/kg) and mass flow mdot (kg/s) through `geometry`
  // (open, with positive areas). The EOS must outlive this object.
  RealGasDuctFlow(const EquationOfState &eos, const ConduitGeometry &geometry, double stagnationEnthalpy,
                  double massFlow);

  // The state of density rho at position x on the energy equation (T > 0 needs V^2 < 2 h0).
  [[nodiscard]] State stateAt(double density, double position) const;
  // Integrates from the inlet density to the outlet, stopping where 1 - V^2/c^2 < 1e-7.
  [[nodiscard]] Outlet integrate(double inletDensity, double relativeTolerance = 1e-11) const;

private:
  const EquationOfState *eos_; // not owned
  ConduitGeometry geometry_;
  double stagnationEnthalpy_;
  double massFlow_;
};

} // namespace blast::gas
