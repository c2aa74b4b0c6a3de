#include "blast/gas/DensityPowerEos.h"

#include "EosParameters.h"

#include <cmath>

namespace blast::gas {

DensityPowerEos::DensityPowerEos(double gamma, double gasConstant, double a, double b)
    : gamma_(gamma), gasConstant_(gasConstant), a_(a), b_(b) {
  detail::checkCaloric("density-power", gamma, gasConstant);
  detail::requireParameter(a >= 0.0 && std::isfinite(a), "density-power", "a must be >= 0 and finite");
  detail::requireParameter(b > 1.0 && std::isfinite(b), "density-power", "b must be > 1 and finite");
  // rho^(b-1) is evaluated in every duct-flow step of a real-gas conduit table: an integer power
  // (the paper's b = 4) by multiplication is exact to an ulp and several times faster than pow.
  const double power = b - 1.0;
  if (power == std::round(power) && power <= 8.0) {
    integerPower_ = static_cast<int>(power);
  }
}

double DensityPowerEos::densityPower(double density) const {
  if (integerPower_ > 0) {
    double result = density;
    for (int i = 1; i < integerPower_; ++i) {
      result *= density;
    }
    return result;
  }
  return std::pow(density, b_ - 1.0);
}

// Eq. (13).
double DensityPowerEos::pressure(double density, double temperature) const {
  checkState(density, temperature);
  return (density + a_ * density * densityPower(density)) * gasConstant_ * temperature;
}

double DensityPowerEos::internalEnergy(double density, double temperature) const {
  checkState(density, temperature);
  return specificHeatVolume() * temperature;
}

double DensityPowerEos::temperature(double density, double internalEnergy) const {
  checkDensity(density);
  checkEnergy(internalEnergy);
  return internalEnergy / specificHeatVolume();
}

// (dP/drho)_s = (dP/drho)_T + (dP/dT)_rho (dT/drho)_s with (dT/drho)_s from (15).
double DensityPowerEos::soundSpeed(double density, double temperature) const {
  checkState(density, temperature);
  const double power = a_ * densityPower(density);
  const double factor = 1.0 + b_ * power + (gamma_ - 1.0) * (1.0 + power) * (1.0 + power);
  return std::sqrt(gasConstant_ * temperature * factor);
}

// Eq. (17).
double DensityPowerEos::isentropeTemperature(double density0, double temperature0, double density) const {
  checkState(density0, temperature0);
  checkDensity(density);
  const double ratio = density / density0;
  const double exponent =
      -(gamma_ - 1.0) * (a_ * densityPower(density0) / (b_ - 1.0)) * (1.0 - densityPower(ratio));
  return temperature0 * std::pow(ratio, gamma_ - 1.0) * std::exp(exponent);
}

double DensityPowerEos::pressureDensityDerivative(double density, double temperature) const {
  checkState(density, temperature);
  return (1.0 + a_ * b_ * densityPower(density)) * gasConstant_ * temperature;
}

double DensityPowerEos::pressureTemperatureDerivative(double density, double temperature) const {
  checkState(density, temperature);
  return (density + a_ * density * densityPower(density)) * gasConstant_;
}

void DensityPowerEos::thermalStates(std::span<const double> density, std::span<const double> internalEnergy,
                                    std::span<double> temperature, std::span<double> pressure) const {
  checkStates(density, internalEnergy);
  const double cv = specificHeatVolume();
  for (std::size_t i = 0; i < density.size(); ++i) {
    temperature[i] = internalEnergy[i] / cv;
    pressure[i] = (density[i] + a_ * density[i] * densityPower(density[i])) * gasConstant_ * temperature[i];
  }
}

} // namespace blast::gas
