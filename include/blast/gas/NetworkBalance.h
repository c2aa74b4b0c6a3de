#pragma once
// Mass and energy balance of the gas in a network:
//   gas now = initial + detonated + added - vented - work on moving walls,
// where `added` is the gas of chambers added while the network ran (a crack chamber opening).

namespace blast::gas {

struct NetworkBalance {
  double initialMass = 0.0;     // kg
  double detonatedMass = 0.0;   // kg
  double addedMass = 0.0;       // kg, initial gas of chambers added during the run
  double ventedMass = 0.0;      // kg, net flow into reservoirs
  double gasMass = 0.0;         // kg, in all non-reservoir chambers now
  double initialEnergy = 0.0;   // J
  double detonatedEnergy = 0.0; // J
  double addedEnergy = 0.0;     // J, internal energy of chambers added during the run
  double ventedEnergy = 0.0;    // J, net stagnation enthalpy carried into reservoirs
  double work = 0.0;            // J, P dV work done by the gas on its walls and bodies
  double gasEnergy = 0.0;       // J, internal energy in all non-reservoir chambers now

  [[nodiscard]] double expectedMass() const { return initialMass + detonatedMass + addedMass - ventedMass; }
  [[nodiscard]] double expectedEnergy() const {
    return initialEnergy + detonatedEnergy + addedEnergy - ventedEnergy - work;
  }
  // Relative errors, scaled by everything that entered the gas.
  [[nodiscard]] double massError() const;
  [[nodiscard]] double energyError() const;
};

} // namespace blast::gas
