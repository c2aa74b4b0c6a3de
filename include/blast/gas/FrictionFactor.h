#pragma once
// The Darcy friction factor of a conduit as a function of the Reynolds number Re = rho V D / mu:
//   laminar (Re <= 2300)   f = C / Re, C = 64 for a circular duct, 96 for a slit between parallel
//                          plates with D = 2 w (White, Fluid Mechanics, 7th ed., Eq. 6.49 and 6.63);
//   turbulent (Re >= 4000) Haaland's explicit form of Colebrook's equation,
//                          1/sqrt(f) = -1.8 log10[(eps/D / 3.7)^1.11 + 6.9 / Re]
//                          (Haaland, J. Fluids Eng. 105, 1983, 89-90; within 2 % of Colebrook);
//   in between             the two blended by the cubic smoothstep in Re, so that f and df/dRe
//                          are continuous.
// The constant factor of Eq. (21) stays the default.
namespace blast::gas {

enum class FrictionModel { constant, reynolds };

struct FrictionLaw {
  FrictionModel model = FrictionModel::constant; // constant: ConduitGeometry::darcyFriction
  double roughness = 0.0;                        // m, absolute wall roughness eps (reynolds)
  double laminarConstant = 64.0;                 // C of f = C/Re: 64 circular, 96 slit
};

// Laminar constants of the two cross sections.
inline constexpr double circularLaminarConstant = 64.0;
inline constexpr double slitLaminarConstant = 96.0;
// The regime limits of the blend.
inline constexpr double laminarReynoldsLimit = 2300.0;
inline constexpr double turbulentReynoldsLimit = 4000.0;

struct FrictionFactor {
  double darcy = 0.0;    // f
  double logSlope = 0.0; // d ln f / d ln Re (-1 laminar)
};

// reynolds > 0, relativeRoughness = eps/D >= 0, laminarConstant > 0.
[[nodiscard]] FrictionFactor darcyFrictionFactor(double reynolds, double relativeRoughness,
                                                 double laminarConstant);

} // namespace blast::gas
