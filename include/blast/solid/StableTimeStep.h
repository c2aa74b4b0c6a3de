#pragma once
// The stable step of the solid's explicit central differences (Courant-Friedrichs-Lewy; Belytschko,
// Liu & Moran, Nonlinear Finite Elements for Continua and Structures, 2000, sec. 6.3):
//   a triangle: dt = 2 A / (l_max c_p), its smallest altitude bound over the P-wave speed
//     c_p = sqrt((lambda + 2 mu) / rho);
//   the cohesive and contact springs together: Gershgorin's bound on their summed stiffness matrix,
//     omega^2 <= max over nodes i of R_i / m_i, R_i the sum of |K_ij| over row i: a cohesive spring of
//     stiffness K between two nodes adds 2 K to each end's row, contact adds its penalty springs'
//     bound (ContactModel::addNodalStiffness). Summed per node, not as one bound per kind of spring:
//     the node with the stiffest contact is seldom the one with the stiffest cohesive springs.
// Elements and springs add stiffness, and the largest eigenvalue of a sum is at most the sum of the
// largest ones (Weyl), so the bounds combine as
//   1 / dt^2 = 1 / dt_e^2 + omega^2 / 4,
// and the step taken is that times the safety factor.
#include <algorithm>
#include <cmath>
#include <span>

namespace blast::solid {

[[nodiscard]] inline double triangleTimeStep(double area, double longestEdge, double lambda, double mu,
                                             double density) {
  return 2.0 * area / longestEdge / std::sqrt((lambda + 2.0 * mu) / density);
}

// omega^2 of the springs, from each node's row bound R_i (N/m) and its mass (kg); 0 without springs.
[[nodiscard]] inline double springFrequencySquared(std::span<const double> rowBound,
                                                   std::span<const double> mass) {
  double omega2 = 0.0;
  for (std::size_t i = 0; i < mass.size(); ++i) {
    if (rowBound[i] > 0.0 && mass[i] > 0.0) {
      omega2 = std::max(omega2, rowBound[i] / mass[i]);
    }
  }
  return omega2;
}

// The step taken: `safety` x the combined bound (springOmega2 = 0 without springs).
[[nodiscard]] inline double combinedTimeStep(double safety, double elementStep, double springOmega2) {
  return safety / std::sqrt(1.0 / (elementStep * elementStep) + springOmega2 / 4.0);
}

} // namespace blast::solid
