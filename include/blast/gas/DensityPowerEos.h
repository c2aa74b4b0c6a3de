#pragma once
// The paper's EOS (13): P = (rho + a rho^b) R T with u = Cv T; isentrope (17); sound speed
// c^2 = R T [1 + a b rho^(b-1) + (gamma-1) (1 + a rho^(b-1))^2] (derived from Eq. 12; docs/physics.md).
#include "blast/gas/EquationOfState.h"

namespace blast::gas {

class DensityPowerEos final : public EquationOfState {
public:
  // gamma in (1, 3], gasConstant > 0 (J/(kg K)), a >= 0 (m^(3(b-1))/kg^(b-1)), b > 1.
  DensityPowerEos(double gamma, double gasConstant, double a, double b);

  [[nodiscard]] std::string name() const override { return "density-power"; }
  [[nodiscard]] double gamma() const override { return gamma_; }
  [[nodiscard]] double gasConstant() const override { return gasConstant_; }
  [[nodiscard]] bool isPerfectGas() const override { return a_ == 0.0; }
  [[nodiscard]] double coefficient() const { return a_; }
  [[nodiscard]] double exponent() const { return b_; }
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
  [[nodiscard]] double densityPower(double density) const; // rho^(b-1)

  double gamma_;
  double gasConstant_;
  double a_;
  double b_;
  int integerPower_ = 0; // b - 1 when it is an integer <= 8, else 0
};

} // namespace blast::gas
