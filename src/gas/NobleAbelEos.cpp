#include "blast/gas/NobleAbelEos.h"

#include "EosParameters.h"

#include <cmath>
#include <limits>

namespace blast::gas {

NobleAbelEos::NobleAbelEos(double gamma, double gasConstant, double covolume)
    : gamma_(gamma), gasConstant_(gasConstant), covolume_(covolume) {
  detail::checkCaloric("noble-abel", gamma, gasConstant);
  detail::requireParameter(covolume >= 0.0 && std::isfinite(covolume), "noble-abel",
                           "covolume must be >= 0 and finite (m^3/kg)");
}

double NobleAbelEos::pressure(double density, double temperature) const {
  checkState(density, temperature);
  return density * gasConstant_ * temperature / (1.0 - covolume_ * density);
}

double NobleAbelEos::internalEnergy(double density, double temperature) const {
  checkState(density, temperature);
  return specificHeatVolume() * temperature;
}

double NobleAbelEos::temperature(double density, double internalEnergy) const {
  checkDensity(density);
  checkEnergy(internalEnergy);
  return internalEnergy / specificHeatVolume();
}

// Along P (v - b)^gamma = const: (dP/drho)_s = gamma P / (rho (1 - b rho)).
double NobleAbelEos::soundSpeed(double density, double temperature) const {
  checkState(density, temperature);
  return std::sqrt(gamma_ * gasConstant_ * temperature) / (1.0 - covolume_ * density);
}

// Cv dT = -P dv with P = R T / (v - b) gives T (v - b)^(gamma-1) = const.
double NobleAbelEos::isentropeTemperature(double density0, double temperature0, double density) const {
  checkState(density0, temperature0);
  checkDensity(density);
  const double ratio = (density * (1.0 - covolume_ * density0)) / (density0 * (1.0 - covolume_ * density));
  return temperature0 * std::pow(ratio, gamma_ - 1.0);
}

double NobleAbelEos::pressureDensityDerivative(double density, double temperature) const {
  checkState(density, temperature);
  const double free = 1.0 - covolume_ * density;
  return gasConstant_ * temperature / (free * free);
}

double NobleAbelEos::pressureTemperatureDerivative(double density, double temperature) const {
  checkState(density, temperature);
  return density * gasConstant_ / (1.0 - covolume_ * density);
}

void NobleAbelEos::thermalStates(std::span<const double> density, std::span<const double> internalEnergy,
                                 std::span<double> temperature, std::span<double> pressure) const {
  checkStates(density, internalEnergy);
  const double cv = specificHeatVolume();
  for (std::size_t i = 0; i < density.size(); ++i) {
    temperature[i] = internalEnergy[i] / cv;
    pressure[i] = density[i] * gasConstant_ * temperature[i] / (1.0 - covolume_ * density[i]);
  }
}

} // namespace blast::gas
