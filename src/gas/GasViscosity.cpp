#include "blast/gas/GasViscosity.h"

#include "FlowChecks.h"

#include <cmath>

namespace blast::gas {

double GasViscosity::at(double temperature) const {
  if (model == ViscosityModel::constant) {
    return reference;
  }
  detail::checkArgument(temperature > 0.0 && std::isfinite(temperature),
                        "viscosity: temperature must be > 0 and finite (K)", temperature);
  const double ratio = temperature / referenceTemperature;
  return reference * ratio * std::sqrt(ratio) * (referenceTemperature + sutherlandTemperature) /
         (temperature + sutherlandTemperature);
}

} // namespace blast::gas
