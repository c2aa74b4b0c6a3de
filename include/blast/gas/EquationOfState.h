#pragma once
// Thermal and caloric equation of state of the detonation products. Every model here has
// u = Cv T with Cv = R/(gamma-1): P is linear in T, so (du/dv)_T = T (dP/dT)_v - P = 0 and
// u depends on T alone (Eq. 13; docs/physics.md). States outside the model's range throw
// blast::SolverError; no function returns NaN. The const functions are called from several
// threads at once (a real-gas table's column solves its nodes in parallel): a model keeps no
// mutable state.
#include <limits>
#include <span>
#include <string>

namespace blast::gas {

class EquationOfState {
public:
  virtual ~EquationOfState() = default;

  [[nodiscard]] virtual std::string name() const = 0;
  // Ratio of specific heats Cp/Cv of the caloric model (1).
  [[nodiscard]] virtual double gamma() const = 0;
  // R (J/(kg K)).
  [[nodiscard]] virtual double gasConstant() const = 0;
  // Cv = R/(gamma-1) (J/(kg K)).
  [[nodiscard]] double specificHeatVolume() const { return gasConstant() / (gamma() - 1.0); }

  [[nodiscard]] virtual double pressure(double density, double temperature) const = 0;       // Pa
  [[nodiscard]] virtual double internalEnergy(double density, double temperature) const = 0; // J/kg
  [[nodiscard]] virtual double temperature(double density, double internalEnergy) const = 0; // K
  // Isentropic sound speed c = sqrt((dP/drho)_s) (m/s).
  [[nodiscard]] virtual double soundSpeed(double density, double temperature) const = 0;
  // Temperature on the isentrope through (density0, temperature0) at `density` (K).
  [[nodiscard]] virtual double isentropeTemperature(double density0, double temperature0,
                                                    double density) const = 0;
  // dP/drho at constant T (Pa m^3/kg) and dP/dT at constant rho (Pa/K), for Jacobians.
  [[nodiscard]] virtual double pressureDensityDerivative(double density, double temperature) const = 0;
  [[nodiscard]] virtual double pressureTemperatureDerivative(double density, double temperature) const = 0;
  // Largest density where the model is valid (kg/m^3); +inf if none.
  [[nodiscard]] virtual double maxDensity() const { return std::numeric_limits<double>::infinity(); }
  // True when P = rho R T exactly (no correction term): the conduits then use the perfect-gas
  // closed forms instead of integrating the real-gas relations.
  [[nodiscard]] virtual bool isPerfectGas() const { return false; }

  // Temperature T(rho, u) and pressure P(rho, T) of many states at once: the network's hot
  // path makes one virtual call per right-hand side instead of two per chamber. The default
  // loops over temperature() and pressure(); the built-in models override it.
  virtual void thermalStates(std::span<const double> density, std::span<const double> internalEnergy,
                             std::span<double> temperature, std::span<double> pressure) const;

protected:
  EquationOfState() = default;
  EquationOfState(const EquationOfState &) = default;
  EquationOfState &operator=(const EquationOfState &) = default;

  // Throw SolverError unless 0 < density < maxDensity() and 0 < temperature (both finite), or
  // 0 < internalEnergy (finite). Inline, so that a final model's checks compile to two compares
  // (its maxDensity() known): they guard every call, and a real-gas table's duct integration
  // makes millions. The messages are built out of line.
  void checkState(double density, double temperature) const {
    if (!(density > 0.0 && density < maxDensity() && temperature > 0.0 &&
          temperature < std::numeric_limits<double>::infinity())) [[unlikely]] {
      rejectState(density, temperature);
    }
  }
  void checkDensity(double density) const {
    if (!(density > 0.0 && density < maxDensity())) [[unlikely]] {
      rejectState(density, 1.0);
    }
  }
  void checkEnergy(double internalEnergy) const {
    if (!(internalEnergy > 0.0 && internalEnergy < std::numeric_limits<double>::infinity())) [[unlikely]] {
      rejectEnergy(internalEnergy);
    }
  }
  // Checks every state of a batch (the same conditions as checkDensity and checkEnergy).
  void checkStates(std::span<const double> density, std::span<const double> internalEnergy) const;

private:
  // The messages of a state the checks above refused (density first, then temperature).
  [[noreturn]] void rejectState(double density, double temperature) const;
  [[noreturn]] void rejectEnergy(double internalEnergy) const;
};

} // namespace blast::gas
