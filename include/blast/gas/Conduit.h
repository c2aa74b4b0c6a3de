#pragma once
// A conduit of the gas network: a crack, an opening, a muzzle or an orifice joining two
// chambers, carrying a steady quasi-1D compressible flow (Section 3.4 of the paper).
#include "blast/gas/ConduitGeometry.h"
#include "blast/gas/FrictionFactor.h"

#include <string>

namespace blast::gas {

// How finely a real-gas conduit's flux Phi(Pb/P0, ln Z) is tabulated (RealGasCharacteristic):
// the default keeps the interpolation error <= 2e-5; a conduit whose geometry is itself rounded
// (a crack, whose f L / D lies within 2.5 % of its own) can take a coarser table that costs a
// fraction of the time to build.
struct CharacteristicResolution {
  double nonIdealitySpacing = 1.0 / 32.0; // dv in ln Z
  int intervals = 128;                    // in Pb/P0
  // > 0 (crack conduits, whose length changes every few steps): a real-gas duct with friction takes
  // its table blended (RealGasCharacteristic's geometric blend) from the tables of the two nodes
  // of a grid of this step in ln(fL/D) around it, built once and shared, instead of one from the
  // duct ODE per length.
  double gridStep = 0.0;

  // dv = 1/8 and 16 intervals: <= 2e-4 of the flux (tests/gas/RealGasConduitTest.cpp), ~4x faster;
  // blended between the nodes of a grid of ratio 1.2 in fL/D (a crack's).
  static CharacteristicResolution coarse() { return {1.0 / 8.0, 16, 0.18232155679395462}; }
};

struct ConduitSpec {
  std::string name;
  int from = -1; // chamber index; positive mass flow goes from `from` to `to`
  int to = -1;
  ConduitGeometry geometry; // inlet at `from`, outlet at `to`
  FrictionLaw friction;     // constant: geometry.darcyFriction; reynolds: f(Re) with the network's viscosity
  std::string opensOn;      // event name ("bullet_exit"): closed until it fires; empty: open
  CharacteristicResolution resolution; // of a real-gas conduit's table
  // Below this deficit 1 - Pb/P0 the flux is taken linear in it (ChamberNetwork.cpp): 4e-6 changes
  // Phi by <= 7e-4 there. A crack's flow near equilibrium is laminar, linear in the pressure
  // difference: a crack conduit may take a wider band (kCrackLinearFlowDeficit).
  double linearFlowDeficit = 4e-6;
};

// The band of crack conduits: within 1e-3 of pressure equilibrium a micron-wide slit's flow is
// laminar (Re -> 0 with the velocity; Poiseuille: linear in Delta P), not the constant-friction
// sqrt(Delta P) law, whose unbounded slope there makes every Newton iteration of a network of
// linked cracks fail. Changes Phi by <= sqrt(2) sqrt(1e-3) / 4 = 1.1e-2 of the choked scale, and
// only within 0.1 % of equilibrium.
inline constexpr double kCrackLinearFlowDeficit = 1e-3;

// The flow through a conduit at one instant.
struct ConduitFlow {
  double massFlow = 0.0;   // kg/s, positive from `from` to `to`
  double energyFlow = 0.0; // W, stagnation enthalpy carried
  double machIn = 0.0;     // at the upstream end
  double machOut = 0.0;    // at the downstream end
  bool choked = false;
};

} // namespace blast::gas
