#include "blast/gas/EquationOfState.h"

#include "blast/core/Error.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace blast::gas {

void EquationOfState::rejectState(double density, double temperature) const {
  std::ostringstream message;
  if (!(density > 0.0) || !std::isfinite(density) || !(density < maxDensity())) {
    message << name() << " EOS: density " << density << " kg/m^3 is outside its range (0, " << maxDensity()
            << ")";
  } else {
    message << name() << " EOS: temperature " << temperature << " K is not positive and finite";
  }
  throw SolverError(message.str());
}

void EquationOfState::rejectEnergy(double internalEnergy) const {
  std::ostringstream message;
  message << name() << " EOS: specific internal energy " << internalEnergy
          << " J/kg is not positive and finite (u = Cv T needs T > 0)";
  throw SolverError(message.str());
}

void EquationOfState::thermalStates(std::span<const double> density, std::span<const double> internalEnergy,
                                    std::span<double> temperature, std::span<double> pressure) const {
  for (std::size_t i = 0; i < density.size(); ++i) {
    temperature[i] = this->temperature(density[i], internalEnergy[i]);
    pressure[i] = this->pressure(density[i], temperature[i]);
  }
}

void EquationOfState::checkStates(std::span<const double> density,
                                  std::span<const double> internalEnergy) const {
  const double upper = maxDensity();
  bool valid = true;
  for (std::size_t i = 0; i < density.size(); ++i) {
    // Written so that NaN fails: no early exit keeps the loop vectorisable.
    valid &= density[i] > 0.0 && density[i] < upper && internalEnergy[i] > 0.0 &&
             internalEnergy[i] < std::numeric_limits<double>::infinity();
  }
  if (!valid) {
    for (std::size_t i = 0; i < density.size(); ++i) {
      checkDensity(density[i]);
      checkEnergy(internalEnergy[i]);
    }
  }
}

} // namespace blast::gas
