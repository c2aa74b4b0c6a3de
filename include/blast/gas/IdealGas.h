#pragma once
// Calorically perfect ideal gas: P = rho R T, u = Cv T.
#include "blast/gas/EquationOfState.h"

namespace blast::gas {

class IdealGas final : public EquationOfState {
public:
  // gamma in (1, 3], gasConstant > 0 (J/(kg K)); otherwise blast::Error.
  IdealGas(double gamma, double gasConstant);

  [[nodiscard]] std::string name() const override { return "ideal-gas"; }
  [[nodiscard]] double gamma() const override { return gamma_; }
  [[nodiscard]] double gasConstant() const override { return gasConstant_; }
  [[nodiscard]] bool isPerfectGas() const override { return true; }
  [[nodiscard]] double pressure(double density, double temperature) const override;
  [[nodiscard]] double internalEnergy(double density, double temperature) const override;
  [[nodiscard]] double temperature(double density, double internalEnergy) const override;
  [[nodiscard]] double soundSpeed(double density, double temperature) const override;
  [[nodiscard]] double isentropeTemperature(double density0, double temperature0,
                                            double density) const override;
  void thermalStates(std::span<const double> density, std::span<const double> internalEnergy,
                     std::span<double> temperature, std::span<double> pressure) const override;
  [[nodiscard]] double pressureDensityDerivative(double density, double temperature) const override;
  [[nodiscard]] double pressureTemperatureDerivative(double density, double temperature) const override;

private:
  double gamma_;
  double gasConstant_;
};

} // namespace blast::gas
