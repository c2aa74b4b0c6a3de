#pragma once
// Dynamic viscosity of the gas, mu(T): constant, or Sutherland's law
//   mu = mu_ref (T / T_ref)^(3/2) (T_ref + S) / (T + S)
// (Sutherland, Phil. Mag. 36, 1893; White, Viscous Fluid Flow, 3rd ed., Eq. 1-36; air:
// mu_ref = 1.716e-5 Pa s at T_ref = 273 K, S = 111 K).
namespace blast::gas {

enum class ViscosityModel { constant, sutherland };

struct GasViscosity {
  ViscosityModel model = ViscosityModel::constant;
  double reference = 1.8e-5;            // Pa s: mu (constant) or mu_ref (Sutherland)
  double referenceTemperature = 273.0;  // K, T_ref
  double sutherlandTemperature = 111.0; // K, S

  // mu at the temperature T > 0 (Pa s).
  [[nodiscard]] double at(double temperature) const;
};

} // namespace blast::gas
