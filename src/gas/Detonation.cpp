#include "blast/gas/Detonation.h"

#include "blast/core/Error.h"
#include "blast/core/NumberText.h"

#include <boost/math/tools/roots.hpp>

#include <cmath>
#include <cstdint>

namespace blast::gas {

double explosionTemperature(const EquationOfState &eos, double density, double pressure) {
  // Every registered EOS is linear in T, so this guess is the root; the bracket search keeps
  // other EOSs (P monotone in T) right.
  const double guess = pressure / eos.pressureTemperatureDerivative(density, 1.0);
  auto residual = [&](double temperature) { return eos.pressure(density, temperature) - pressure; };
  if (residual(guess) == 0.0) {
    return guess;
  }
  boost::math::tools::eps_tolerance<double> tolerance(50);
  std::uintmax_t iterations = 200;
  const auto [lo, hi] =
      boost::math::tools::bracket_and_solve_root(residual, guess, 2.0, true, tolerance, iterations);
  return 0.5 * (lo + hi);
}

double explosionSpecificEnergy(const ChargeSpec &charge, const EquationOfState &eos) {
  if (charge.specificEnergy > 0.0) {
    return charge.specificEnergy;
  }
  try {
    const double temperature = charge.pressure > 0.0
                                   ? explosionTemperature(eos, charge.density, charge.pressure)
                                   : charge.temperature;
    return eos.internalEnergy(charge.density, temperature);
  } catch (const SolverError &e) {
    throw InputError("the explosion state (density " + numberText(charge.density) +
                     " kg/m^3) is outside the '" + eos.name() + "' equation of state: " + e.what());
  }
}

std::vector<DetonationEvent> detonationSchedule(const ChargeSpec &charge, const EquationOfState &eos) {
  std::vector<DetonationEvent> events;
  const int cells = charge.cells < 1 ? 1 : charge.cells;
  events.reserve(static_cast<std::size_t>(cells));
  const double cellMass = charge.mass / cells;
  const double cellTime = cells > 1 ? charge.columnLength / (cells * charge.detonationVelocity) : 0.0;
  const bool occupiesVolume = charge.density > 0.0;
  const double specificEnergy =
      occupiesVolume || charge.specificEnergy > 0.0 ? explosionSpecificEnergy(charge, eos) : 0.0;
  for (int k = 0; k < cells; ++k) {
    DetonationEvent event;
    event.time = charge.time + (cells > 1 ? (k + 1) * cellTime : 0.0);
    event.chamber = charge.chamber;
    event.mass = cellMass;
    event.specificEnergy = specificEnergy;
    event.temperature = specificEnergy > 0.0 ? 0.0 : charge.temperature;
    event.volume = occupiesVolume ? cellMass / charge.density : 0.0;
    if (k == cells - 1 && !charge.name.empty()) {
      event.completes = charge.name + "_detonated";
    }
    events.push_back(event);
  }
  return events;
}

} // namespace blast::gas
