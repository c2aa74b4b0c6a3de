#pragma once
// Detonation sources: a charge turns into gas at once (Examples 1-2 of the paper) or as a
// column of N explosion cells that detonate in turn at the velocity of detonation (Example 3).
//
// The explosion state is the products' state the instant a cell has turned into gas, before
// they expand: density rho_exp (the explosive's), pressure, temperature and specific internal
// energy tied by the EOS. A charge states it exactly once: by its specific internal energy
// u_exp (on the EOS's datum u = Cv T), by its temperature, or (with its density) by its
// pressure. With a density the undetonated explosive occupies mass / rho_exp of its chamber
// and each cell gives that volume back to the gas.
#include "blast/gas/EquationOfState.h"

#include <string>
#include <vector>

namespace blast::gas {

struct ChargeSpec {
  std::string name; // optional; its last cell fires the event `<name>_detonated`
  int chamber = -1;
  double mass = 0.0;    // kg of explosive
  double density = 0.0; // kg/m^3 of the explosive (rho_exp), or 0: it occupies no volume
  // Exactly one of the next three is > 0.
  double specificEnergy = 0.0;     // J/kg, u_exp of the products
  double temperature = 0.0;        // K of the products at the explosion state
  double pressure = 0.0;           // Pa at the explosion state (needs `density`)
  double time = 0.0;               // s, when detonation starts
  int cells = 1;                   // explosion cells (1: instantaneous)
  double columnLength = 0.0;       // m, with cells > 1
  double detonationVelocity = 0.0; // m/s, with cells > 1
};

// One cell turning into gas: an instantaneous source of mass and energy, and the volume its
// explosive held.
struct DetonationEvent {
  double time = 0.0; // s
  int chamber = -1;
  double mass = 0.0;           // kg
  double specificEnergy = 0.0; // J/kg, or 0 when `temperature` is given without a density
  double temperature = 0.0;    // K, or 0
  double volume = 0.0;         // m^3 released to the gas (mass / rho_exp), 0 without a density
  std::string completes;       // on a named charge's last cell: the event it fires
};

// The cells of a charge in time order. Cell k (k = 0..N-1) detonates when the front has run
// through it: t = time + (k + 1) L / (N VOD), so the column is consumed at time + L / VOD.
// An instantaneous charge (cells == 1) is one event at `time`. With a density the specific
// energy is resolved from the stated explosion state by `eos`.
std::vector<DetonationEvent> detonationSchedule(const ChargeSpec &charge, const EquationOfState &eos);

// u_exp (J/kg) of a charge that states its specific energy, or its temperature or pressure
// together with its density. Throws blast::InputError when the state is outside the EOS.
double explosionSpecificEnergy(const ChargeSpec &charge, const EquationOfState &eos);

// T (K) with P(rho, T) = pressure: P rises with T in every EOS of the registry.
double explosionTemperature(const EquationOfState &eos, double density, double pressure);

} // namespace blast::gas
