// The springs' stable step (StableTimeStep.h) against the exact largest frequency of spring-mass
// systems, and central differences run at it.
#include <blast/solid/StableTimeStep.h>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

using namespace blast::solid;

namespace {

struct Spring {
  std::size_t a;
  std::size_t b;
  double stiffness;
  int kind; // 0: a cohesive spring, 1: a contact spring
};

// A random chain of masses with a few extra springs across it, of two kinds; the extra springs
// crowd near one end for one kind and near the other for the other, as contact and cohesion do.
struct SpringSystem {
  std::vector<double> mass;
  std::vector<Spring> springs;

  SpringSystem() = default;
  explicit SpringSystem(unsigned seed, std::size_t nodes = 24) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (std::size_t i = 0; i < nodes; ++i) {
      mass.push_back(0.02 + unit(random)); // kg: a range of 50 like split node copies
    }
    for (std::size_t i = 0; i + 1 < nodes; ++i) {
      springs.push_back({i, i + 1, 1.0e9 * (0.5 + unit(random)), i < nodes / 2 ? 0 : 1});
    }
    for (std::size_t k = 0; k < nodes / 2; ++k) {
      const auto a = static_cast<std::size_t>(unit(random) * static_cast<double>(nodes / 2));
      const std::size_t b = std::min(nodes - 1, a + 2 + k % 3);
      const int kind = static_cast<int>(k % 2);
      springs.push_back(
          {kind == 0 ? a : nodes - 1 - a, kind == 0 ? b : nodes - 1 - b, 3.0e9 * (0.5 + unit(random)), kind});
    }
  }

  [[nodiscard]] Eigen::MatrixXd stiffness() const {
    const auto n = static_cast<Eigen::Index>(mass.size());
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
    for (const Spring &s : springs) {
      const auto a = static_cast<Eigen::Index>(s.a);
      const auto b = static_cast<Eigen::Index>(s.b);
      k(a, a) += s.stiffness;
      k(b, b) += s.stiffness;
      k(a, b) -= s.stiffness;
      k(b, a) -= s.stiffness;
    }
    return k;
  }

  // The exact omega_max^2: the largest eigenvalue of M^-1/2 K M^-1/2.
  [[nodiscard]] double omegaSquared() const {
    const auto n = static_cast<Eigen::Index>(mass.size());
    Eigen::VectorXd scale(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      scale(i) = 1.0 / std::sqrt(mass[static_cast<std::size_t>(i)]);
    }
    const Eigen::MatrixXd scaled = scale.asDiagonal() * stiffness() * scale.asDiagonal();
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(scaled).eigenvalues().maxCoeff();
  }

  // Row bounds 2 K per spring end, of the springs of `kind` (or of all for kind < 0).
  [[nodiscard]] std::vector<double> rowBound(int kind) const {
    std::vector<double> bound(mass.size(), 0.0);
    for (const Spring &s : springs) {
      if (kind < 0 || s.kind == kind) {
        bound[s.a] += 2.0 * s.stiffness;
        bound[s.b] += 2.0 * s.stiffness;
      }
    }
    return bound;
  }

  // Largest |x| over `steps` central-difference steps of dt from a random start.
  [[nodiscard]] double largestDisplacement(double dt, int steps) const {
    const Eigen::MatrixXd k = stiffness();
    const auto n = static_cast<Eigen::Index>(mass.size());
    Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
    Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd inverseMass(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      inverseMass(i) = 1.0 / mass[static_cast<std::size_t>(i)];
    }
    double largest = 0.0;
    for (int step = 0; step < steps; ++step) {
      v -= 0.5 * dt * inverseMass.cwiseProduct(k * x);
      x += dt * v;
      v -= 0.5 * dt * inverseMass.cwiseProduct(k * x);
      largest = std::max(largest, x.cwiseAbs().maxCoeff());
    }
    return largest;
  }
};

} // namespace

TEST_CASE("springs' stable step: a bound on the exact frequency, tighter summed per node",
          "[solid][timestep]") {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const SpringSystem system(seed);
    const double exact = system.omegaSquared();
    const double perNode = springFrequencySquared(system.rowBound(-1), system.mass);
    const double perKind = springFrequencySquared(system.rowBound(0), system.mass) +
                           springFrequencySquared(system.rowBound(1), system.mass);
    // Gershgorin: every eigenvalue lies within max_i R_i / m_i (an upper bound, never below).
    CHECK(perNode >= exact * (1.0 - 1e-12));
    // Summed per node it is never looser than one bound per kind of spring added up.
    CHECK(perNode <= perKind * (1.0 + 1e-12));
  }
  // A light node at each end of a chain, one held by a stiff cohesive spring, the other by a stiff
  // contact spring: one bound per kind counts both, the per-node sum the worse of the two.
  SpringSystem ends;
  ends.mass = {0.05, 1.0, 1.0, 0.05};
  ends.springs = {{0, 1, 4.0e9, 0}, {1, 2, 1.0e9, 0}, {2, 3, 4.0e9, 1}};
  const double perNode = springFrequencySquared(ends.rowBound(-1), ends.mass);
  CHECK(perNode == Approx(2.0 * 4.0e9 / 0.05).epsilon(1e-14));
  CHECK(perNode >= ends.omegaSquared());
  CHECK(springFrequencySquared(ends.rowBound(0), ends.mass) +
            springFrequencySquared(ends.rowBound(1), ends.mass) ==
        Approx(2.0 * perNode).epsilon(1e-14));
}

TEST_CASE("springs' stable step: central differences stay bounded at it, not above the exact one",
          "[solid][timestep]") {
  const double noElement = std::numeric_limits<double>::infinity();
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const SpringSystem system(seed);
    const double step =
        combinedTimeStep(1.0, noElement, springFrequencySquared(system.rowBound(-1), system.mass));
    const double critical = 2.0 / std::sqrt(system.omegaSquared());
    REQUIRE(step <= critical);
    // At the bound (safety 1): the leapfrog's amplitude stays within a few times the start's 1.
    CHECK(system.largestDisplacement(step, 20000) < 10.0);
    // Just above the exact critical step the highest mode grows every step: the test can fail.
    CHECK(system.largestDisplacement(1.02 * critical, 20000) > 1.0e6);
  }
}

TEST_CASE("stable step of elements and springs combined", "[solid][timestep]") {
  // 1/dt^2 = 1/dt_e^2 + omega^2/4, times the safety.
  CHECK(combinedTimeStep(0.5, 2.0e-6, 0.0) == Approx(1.0e-6).epsilon(1e-14));
  const double omega2 = 4.0 / (1.0e-6 * 1.0e-6);
  CHECK(combinedTimeStep(1.0, 1.0e-6, omega2) == Approx(1.0e-6 / std::sqrt(2.0)).epsilon(1e-14));
  // A triangle's step is its smallest altitude over c_p: a right isosceles triangle of legs 1 m.
  const double lambda = 1.0e10;
  const double mu = 1.0e10;
  const double density = 3000.0;
  CHECK(triangleTimeStep(0.5, std::sqrt(2.0), lambda, mu, density) ==
        Approx((1.0 / std::sqrt(2.0)) / std::sqrt((lambda + 2.0 * mu) / density)).epsilon(1e-14));
}
