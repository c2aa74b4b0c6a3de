#pragma once
// Steady isentropic expansion of a real gas from a chamber at rest (rho0, T0), for any EOS of the
// registry (u = Cv T, P linear in T): along s = const the temperature is the EOS's own isentrope
// (Eqs. 12 and 15-17 for Eq. 13), h = u + P/rho, the energy equation h0 = h + V^2/2 gives
// V = sqrt(2 (h0 - h)), and the mass flux G = rho V peaks where V equals the EOS's sound speed
// (dG/drho = (V^2 - c^2)/V since dh = dP/rho and dP = c^2 drho on the isentrope; e.g. Thompson,
// Compressible Fluid Dynamics, 1972, Sec. 5.3). For a perfect gas these are the relations of
// IsentropicFlow.h with M = V/c.
#include "blast/gas/EquationOfState.h"
#include "blast/gas/IsentropicFlow.h"

namespace blast::gas {

class RealGasIsentrope {
public:
  struct State {
    double density = 0.0;     // kg/m^3
    double temperature = 0.0; // K
    double pressure = 0.0;    // Pa
    double enthalpy = 0.0;    // J/kg, static h = u + P/rho
    double velocity = 0.0;    // m/s
    double soundSpeed = 0.0;  // m/s, the EOS's c(rho, T)
    double massFlux = 0.0;    // kg/(m^2 s), rho V
    [[nodiscard]] double mach() const { return velocity / soundSpeed; }
  };

  // density0 in (0, maxDensity), temperature0 > 0; the EOS must outlive this object.
  RealGasIsentrope(const EquationOfState &eos, double density0, double temperature0);

  // The state on the isentrope at `density` in (0, density0].
  [[nodiscard]] State at(double density) const;
  [[nodiscard]] const State &stagnation() const { return stagnation_; }
  // The sonic (choking) state: V = c, the largest mass flux.
  [[nodiscard]] const State &sonic() const { return sonic_; }
  // The subsonic state whose static pressure is `pressure` in [sonic().pressure, P0].
  [[nodiscard]] State atPressure(double pressure) const;
  // The state carrying mass flux G in [0, sonic().massFlux] on the branch.
  [[nodiscard]] State atMassFlux(double massFlux, Branch branch) const;
  // dG/dP along the isentrope at a state, (V^2 - c^2)/(V c^2) (s/m): <= 0 on the subsonic branch.
  [[nodiscard]] static double massFluxPressureSlope(const State &state);
  // rho0 sqrt(gamma R T0) (kg/(m^2 s)): the network's flux unit, the perfect-gas rho0 c0.
  [[nodiscard]] double referenceMassFlux() const { return referenceMassFlux_; }
  [[nodiscard]] const EquationOfState &eos() const { return *eos_; }

private:
  const EquationOfState *eos_; // not owned
  State stagnation_;
  State sonic_;
  double referenceMassFlux_ = 0.0;
};

} // namespace blast::gas
