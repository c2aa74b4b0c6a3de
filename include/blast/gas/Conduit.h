#pragma once
// A conduit of the gas network: a crack, an opening, a muzzle or an orifice joining two
// chambers, carrying a steady quasi-1D compressible flow (Section 3.4 of the paper).
#include "blast/gas/ConduitGeometry.h"
#include "blast/gas/FrictionFactor.h"

#include <string>

namespace blast::gas {

struct ConduitSpec {
  std::string name;
  int from = -1; // chamber index; positive mass flow goes from `from` to `to`
  int to = -1;
  ConduitGeometry geometry; // inlet at `from`, outlet at `to`
  FrictionLaw friction;     // constant: geometry.darcyFriction; reynolds: f(Re) with the network's viscosity
  std::string opensOn;      // event name ("bullet_exit"): closed until it fires; empty: open
};

// The flow through a conduit at one instant.
struct ConduitFlow {
  double massFlow = 0.0;   // kg/s, positive from `from` to `to`
  double energyFlow = 0.0; // W, stagnation enthalpy carried
  double machIn = 0.0;     // at the upstream end
  double machOut = 0.0;    // at the downstream end
  bool choked = false;
};

} // namespace blast::gas
