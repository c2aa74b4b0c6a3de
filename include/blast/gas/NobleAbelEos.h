#pragma once
// Noble-Abel (co-volume) gas: P = rho R T / (1 - b rho), u = Cv T. Isentrope
// T (1/rho - b)^(gamma-1) = const, c^2 = gamma R T / (1 - b rho)^2 (e.g. Johnston, "The
// Noble-Abel equation of state: thermodynamic derivations for ballistics modelling", DSTO-TN-0670, 2005).
#include "blast/gas/EquationOfState.h"

#include <limits>

namespace blast::gas {

class NobleAbelEos final : public EquationOfState {
public:
  // gamma in (1, 3], gasConstant > 0 (J/(kg K)), covolume >= 0 (m^3/kg).
  NobleAbelEos(double gamma, double gasConstant, double covolume);

  [[nodiscard]] std::string name() const override { return "noble-abel"; }
  [[nodiscard]] double gamma() const override { return gamma_; }
  [[nodiscard]] double gasConstant() const override { return gasConstant_; }
  [[nodiscard]] bool isPerfectGas() const override { return covolume_ == 0.0; }
  [[nodiscard]] double covolume() const { return covolume_; }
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
  // 1/covolume (kg/m^3); inline, so that the checks of every call compile to compares.
  [[nodiscard]] double maxDensity() const override {
    return covolume_ > 0.0 ? 1.0 / covolume_ : std::numeric_limits<double>::infinity();
  }

private:
  double gamma_;
  double gasConstant_;
  double covolume_;
};

} // namespace blast::gas
