#pragma once
// A chamber of the gas network: a well-mixed volume of detonation gas (borehole, gun
// chamber, crack zone) or a reservoir of fixed state (the atmosphere).
#include <string>
#include <vector>

namespace blast::gas {

// How a chamber's volume evolves.
enum class VolumeLaw {
  constant, // fixed volume
  table,    // prescribed V(t), piecewise linear
  body,     // initial volume plus the bore area times a moving body's travel
  external  // set from outside every step (coupling with a solid)
};

struct ChamberSpec {
  std::string name;
  double volume = 0.0;                  // m^3, initial volume
  bool reservoir = false;               // fixed state, infinite capacity
  double pressure = 101325.0;           // Pa, initial (or fixed) gas pressure
  double temperature = 300.0;           // K, initial (or fixed) gas temperature
  std::vector<double> volumeTableTime;  // s, with VolumeLaw::table
  std::vector<double> volumeTableValue; // m^3
};

// The thermodynamic state of a chamber at one instant, derived from its mass and energy.
struct ChamberState {
  double mass = 0.0;           // kg
  double energy = 0.0;         // J, total internal energy U
  double volume = 0.0;         // m^3
  double volumeRate = 0.0;     // m^3/s
  double density = 0.0;        // kg/m^3
  double specificEnergy = 0.0; // J/kg
  double temperature = 0.0;    // K
  double pressure = 0.0;       // Pa
  double soundSpeed = 0.0;     // m/s, sqrt(gamma R T): the flux unit (not a real gas's own c)
  double enthalpy = 0.0;       // J/kg, stagnation enthalpy h0 = u + P/rho of gas leaving the chamber
};

} // namespace blast::gas
