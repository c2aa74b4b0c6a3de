#pragma once
// One conduit carrying a real gas from a chamber at rest (rho0, T0) to a back pressure Pb: the
// gas accelerates along the EOS's isentrope into the inlet (RealGasIsentrope), then through the
// duct. Without friction the whole expansion is isentropic (the exit state is the isentrope's at
// Pb, or the sonic state of the narrowest section); with friction the 1D equations are integrated
// with the EOS (RealGasDuctFlow) and the inlet density is found by bracketed root finding so that
// the exit pressure equals Pb, or the flow chokes. The perfect-gas solver (ConduitSolver.h) is
// the exact fast path of the same relations for an EOS with isPerfectGas().
//
// Fluxes use the network's unit: Phi = mdot / (A_in rho0 sqrt(gamma R T0)); Mach numbers are
// V/c with the EOS's sound speed. In a choked diverging nozzle the exit state is the isentropic
// subsonic one at the choking back pressure, or the supersonic design state below its pressure
// (no real-gas shock relations: the flux, all the network uses, is exact either way).
#include "blast/gas/ConduitGeometry.h"
#include "blast/gas/ConduitSolver.h"
#include "blast/gas/EquationOfState.h"
#include "blast/gas/RealGasIsentrope.h"

namespace blast::gas {

class RealGasConduit {
public:
  // The EOS must outlive this object.
  RealGasConduit(const ConduitGeometry &geometry, const EquationOfState &eos, double density0,
                 double temperature0, FlowMode mode);

  [[nodiscard]] const ConduitChoking &choking() const { return choking_; }
  // backPressureRatio r = Pb/P0 (clamped to [0, 1]; r >= 1: no flow).
  [[nodiscard]] ConduitSolution solve(double backPressureRatio) const;
  [[nodiscard]] const RealGasIsentrope &isentrope() const { return isentrope_; }

private:
  struct DuctExit {
    double pressure = 0.0;
    double mach = 0.0;
    double inletMach = 0.0;
    double massFlux = 0.0;      // G1 (kg/(m^2 s)) at the inlet
    double chokingMargin = 0.0; // 1 - M_exit^2 if not choked, -(L - x_choke)/L if choked
  };
  [[nodiscard]] DuctExit ductExit(double inletDensity) const;
  [[nodiscard]] ConduitSolution solveNozzle(double r) const;
  [[nodiscard]] ConduitSolution solveDuct(double r) const;
  [[nodiscard]] ConduitSolution chokedSolution(double r) const;

  const EquationOfState *eos_; // not owned
  ConduitGeometry geometry_;   // the duct solved (paper mode: the outlet area is the inlet's)
  bool closed_ = false;
  bool friction_ = false;
  double areaRatio_ = 1.0; // A2/A1
  RealGasIsentrope isentrope_;
  ConduitChoking choking_;
  double chokingInletDensity_ = 0.0; // ducts with friction
};

// One-shot conveniences (each builds the isentrope and the choking state).
[[nodiscard]] ConduitSolution solveRealGasConduit(const ConduitGeometry &geometry, const EquationOfState &eos,
                                                  double density0, double temperature0,
                                                  double backPressureRatio, FlowMode mode);

} // namespace blast::gas
