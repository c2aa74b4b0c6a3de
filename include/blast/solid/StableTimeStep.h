#pragma once
// The stable step of the solid's explicit central differences (Courant-Friedrichs-Lewy; Belytschko,
// Liu & Moran, Nonlinear Finite Elements for Continua and Structures, 2000, sec. 6.3):
//   a triangle: dt = 2 A / (l_max c_p), its smallest altitude bound over the P-wave speed
//     c_p = sqrt((lambda + 2 mu) / rho);
//   cohesive springs: a Gershgorin bound per node, omega^2 <= sum over its springs of 2 K / m (each
//     spring joins two nodes of similar mass moving against each other);
//   contact springs: ContactModel::stableTimeStep.
// Springs and elements add stiffness, so the bounds combine as
//   1 / dt^2 = 1 / dt_e^2 + omega_s^2 / 4 + 1 / dt_c^2,
// and the step taken is that times the safety factor.
#include <algorithm>
#include <cmath>
#include <span>

namespace blast::solid {

[[nodiscard]] inline double triangleTimeStep(double area, double longestEdge, double lambda, double mu,
                                             double density) {
  return 2.0 * area / longestEdge / std::sqrt((lambda + 2.0 * mu) / density);
}

// omega_s^2 of the springs, from each node's summed spring stiffness (N/m) and its mass (kg).
[[nodiscard]] inline double springFrequencySquared(std::span<const double> nodeStiffness,
                                                   std::span<const double> mass) {
  double omega2 = 0.0;
  for (std::size_t i = 0; i < mass.size(); ++i) {
    omega2 = std::max(omega2, 2.0 * nodeStiffness[i] / mass[i]);
  }
  return omega2;
}

// The step taken: `safety` x the combined bound; contactStep = +infinity without contact springs.
[[nodiscard]] inline double combinedTimeStep(double safety, double elementStep, double springOmega2,
                                             double contactStep) {
  double inverseSquare = 1.0 / (elementStep * elementStep) + springOmega2 / 4.0;
  if (std::isfinite(contactStep)) {
    inverseSquare += 1.0 / (contactStep * contactStep);
  }
  return safety / std::sqrt(inverseSquare);
}

} // namespace blast::solid
