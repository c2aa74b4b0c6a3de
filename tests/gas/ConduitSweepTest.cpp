// The conduit flux over the whole back-pressure range, 0 <= Pb/P0 <= 1 - 1e-12, for every conduit
// kind and both flow modes, against a brute-force reference that shares nothing with the solver:
// long double arithmetic, the exit pressure as a function of M1 from the textbook relations (Shapiro,
// The Dynamics and Thermodynamics of Compressible Fluid Flow, Ch. 4, 6 and 8; the influence-coefficient
// ODE integrated by fixed-step RK4), and plain bisection on M1 for the exit pressure Pb.
#include "blast/gas/ConduitCharacteristic.h"
#include "blast/gas/ConduitSolver.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <string>
#include <vector>

using blast::gas::ConduitCharacteristic;
using blast::gas::ConduitGeometry;
using blast::gas::FlowMode;
using blast::gas::solveConduit;

namespace {

using Real = long double;

struct Reference {
  Real a1, a2, length, frictionPerDiameter, gamma;
  int steps = 64; // the first RK4 step of the area + friction ODE is length / steps

  [[nodiscard]] Real k() const { return 0.5L * (gamma - 1.0L); }
  [[nodiscard]] Real e() const { return (gamma + 1.0L) / (2.0L * (gamma - 1.0L)); }
  // ln(Phi) with Phi = M (1 + k M^2)^(-e): the isentropic mass flux of the inlet.
  [[nodiscard]] Real logFlux(Real x) const { return 0.5L * std::log(x) - e() * std::log1p(k() * x); }
  // Fanno's fL*/D as a function of X = M^2.
  [[nodiscard]] Real fannoStar(Real x) const {
    return (1.0L - x) / (gamma * x) +
           (gamma + 1.0L) / (2.0L * gamma) * std::log((gamma + 1.0L) * x / (2.0L + (gamma - 1.0L) * x));
  }

  // fL*/D(X1) - fL*/D(X1 e^z), without the cancellation of the two O(1/X1) terms.
  [[nodiscard]] Real fannoDrop(Real x1, Real z) const {
    return -std::expm1(-z) / (gamma * x1) +
           (gamma + 1.0L) / (2.0L * gamma) * (-z - std::log1p(k() * x1) + std::log1p(k() * x1 * std::exp(z)));
  }

  // Bisection in t = ln X on [low, high] for the sign change of an increasing g(t).
  template <class G> static Real bisect(const G &g, Real low, Real high, int iterations) {
    for (int i = 0; i < iterations; ++i) {
      const Real middle = 0.5L * (low + high);
      (g(middle) < 0.0L ? low : high) = middle;
    }
    return 0.5L * (low + high);
  }

  // ln(P_exit/P0) of the subsonic flow entering at X1 = M1^2; nullopt when it chokes inside.
  [[nodiscard]] std::optional<Real> logExitPressure(Real x1) const {
    const Real inletPressure = -gamma / (gamma - 1.0L) * std::log1p(k() * x1);
    const bool friction = frictionPerDiameter > 0.0L && length > 0.0L;
    if (!friction && a1 == a2) {
      return inletPressure; // orifice: the exit is the inlet
    }
    if (!friction) {
      // Area-Mach relation: Phi(M2) A2 = Phi(M1) A1, subsonic branch.
      const Real target = logFlux(x1) + std::log(a1 / a2);
      if (target > logFlux(1.0L)) {
        return std::nullopt;
      }
      const Real t2 = bisect([&](Real t) { return logFlux(std::exp(t)) - target; }, -120.0L, 0.0L, 200);
      return -gamma / (gamma - 1.0L) * std::log1p(k() * std::exp(t2));
    }
    Real x2 = 0.0L;
    Real z = 0.0L; // ln X2 - ln X1 - 2 ln(A1/A2)
    if (a1 == a2) {
      // Fanno: fL*/D(X1) - fL*/D(X2) = fL/D with X2 = X1 e^z, increasing in z on the subsonic branch.
      const Real fld = frictionPerDiameter * length;
      if (fannoStar(x1) < fld) {
        return std::nullopt;
      }
      z = bisect([&](Real zz) { return fannoDrop(x1, zz) - fld; }, 0.0L, -std::log(x1), 200);
      x2 = x1 * std::exp(z);
    } else {
      // d ln X/dx = (1 + kX)/(1 - X) (-2 A'/A + gamma X f/D) (Shapiro Table 8.1), written for
      // z = ln X - ln X1 - 2 ln(A1/A) so that small X keeps its digits.
      const Real slope = (a2 - a1) / length;
      const auto machSquared = [&](Real zz, Real x) {
        const Real ratio = a1 / (a1 + slope * x);
        return x1 * ratio * ratio * std::exp(zz);
      };
      const auto rate = [&](Real zz, Real x) {
        const Real m2 = machSquared(zz, x);
        const Real logArea = slope / (a1 + slope * x);
        return (1.0L + k() * m2) / (1.0L - m2) * (-2.0L * logArea + gamma * m2 * frictionPerDiameter) +
               2.0L * logArea;
      };
      // Classical RK4 with step doubling (Richardson error estimate); a step whose stages reach
      // X >= 1 is halved, and a step collapsing below 1e-13 L means the flow chokes inside.
      // If any stage passes M = 1 the step is rejected, so a subsonic trajectory is never mistaken
      // for a choked one by more than the minimum step.
      const auto rk4 = [&](Real zz, Real x, Real h, bool &sonic) {
        const Real r1 = rate(zz, x);
        const Real r2 = rate(zz + 0.5L * h * r1, x + 0.5L * h);
        const Real r3 = rate(zz + 0.5L * h * r2, x + 0.5L * h);
        const Real r4 = rate(zz + h * r3, x + h);
        const Real next = zz + h / 6.0L * (r1 + 2.0L * r2 + 2.0L * r3 + r4);
        for (const Real stage : {zz + 0.5L * h * r1, zz + 0.5L * h * r2, zz + h * r3, next}) {
          sonic = sonic || !(machSquared(stage, x + h) < 1.0L) || !std::isfinite(stage);
        }
        return next;
      };
      Real x = 0.0L;
      Real h = length / steps;
      while (x < length) {
        h = std::min(h, length - x);
        bool sonic = false;
        const Real full = rk4(z, x, h, sonic);
        const Real half = rk4(z, x, 0.5L * h, sonic);
        const Real both = rk4(half, x + 0.5L * h, 0.5L * h, sonic);
        const Real error = std::abs(both - full) / 15.0L;
        const Real tolerance = 1e-12L * std::max(std::abs(z), x1);
        if (sonic || error > tolerance) {
          h *= sonic ? 0.5L : std::max(0.2L, 0.9L * std::pow(tolerance / error, 0.2L));
          if (h < 1e-13L * length) {
            return std::nullopt;
          }
          continue;
        }
        z = both + (both - full) / 15.0L;
        x += h;
        h *= error > 0.0L ? std::min(2.0L, 0.9L * std::pow(tolerance / error, 0.2L)) : 2.0L;
      }
      x2 = machSquared(z, length);
    }
    // P2/P1 = (A1 M1)/(A2 M2) sqrt(T2/T1) (mass conservation at constant T0), with
    // ln(A1 M1/(A2 M2)) = -z/2.
    return inletPressure - 0.5L * z + 0.5L * (std::log1p(k() * x1) - std::log1p(k() * x2));
  }

  // The largest X1 whose flow stays subsonic to the exit: bisection on that predicate (a scalar
  // ODE's trajectories do not cross, so it is monotone in X1).
  // The bracket's subsonic end is kept (its midpoint may choke, and a choked flow has no exit
  // pressure to read).
  void findChoking() {
    Real low = -70.0L;
    Real high = 0.0L;
    for (int i = 0; i < 64; ++i) {
      const Real middle = 0.5L * (low + high);
      (logExitPressure(std::exp(middle)) ? low : high) = middle;
    }
    chokeX1 = std::exp(low);
    chokeLogExit = logExitPressure(chokeX1).value();
  }
  Real chokeX1 = 1.0L;
  Real chokeLogExit = 0.0L;

  // Phi(r): the choked flux below r_choke; above, the root in X1 of ln P_exit(X1) = ln Pb by the
  // Illinois variant of regula falsi on [0, X1_choke] (ln P_exit ~ -c X1 is nearly linear there).
  [[nodiscard]] double flux(double r) const {
    if (!(r < 1.0)) {
      return 0.0;
    }
    if (!(r > 0.0) || std::log(static_cast<Real>(r)) <= chokeLogExit) {
      return static_cast<double>(std::exp(logFlux(chokeX1)));
    }
    const Real target = std::log(static_cast<Real>(r));
    Real a = 0.0L;
    Real b = chokeX1;
    Real fa = -target;
    Real fb = chokeLogExit - target;
    int side = 0;
    for (int i = 0; i < 200 && b - a > 1e-18L * b; ++i) {
      const Real c = (a * fb - b * fa) / (fb - fa);
      const Real fc = logExitPressure(c).value() - target; // c lies in [0, X1_choke]: subsonic
      if (fc == 0.0L) {
        a = b = c;
        break;
      }
      if ((fc > 0.0L) == (fa > 0.0L)) {
        a = c;
        fa = fc;
        fb *= side == -1 ? 0.5L : 1.0L;
        side = -1;
      } else {
        b = c;
        fb = fc;
        fa *= side == 1 ? 0.5L : 1.0L;
        side = 1;
      }
    }
    return static_cast<double>(std::exp(logFlux(0.5L * (a + b))));
  }
};

Reference referenceOf(const ConduitGeometry &g, double gamma, FlowMode mode) {
  const double outlet = mode == FlowMode::paper ? g.inletArea : g.outletArea;
  const double perDiameter = g.darcyFriction > 0.0 ? g.darcyFriction / g.hydraulicDiameter : 0.0;
  Reference reference{g.inletArea, outlet, g.length, perDiameter, gamma};
  reference.findChoking();
  return reference;
}

// Pb/P0 from 0 to 1 - 1e-12: uniform in sqrt(1 - r) plus decades of deficit down to 1e-12.
std::vector<double> sweep(int uniform) {
  std::vector<double> r;
  for (int i = 0; i <= uniform; ++i) {
    const double s = 1.0 - static_cast<double>(i) / uniform;
    r.push_back(1.0 - s * s);
  }
  for (int decade = 2; decade <= 12; ++decade) {
    for (const double mantissa : {3.0, 1.0}) {
      r.push_back(1.0 - mantissa * std::pow(10.0, -decade));
    }
  }
  std::sort(r.begin(), r.end());
  r.erase(std::unique(r.begin(), r.end()), r.end());
  return r;
}

struct NamedGeometry {
  std::string name;
  ConduitGeometry geometry;
};

} // namespace

TEST_CASE("conduit sweep: the flux is monotone, continuous and equals a brute-force reference",
          "[gas][conduit]") {
  const double gamma = 1.21;
  const std::vector<NamedGeometry> geometries = {
      {"orifice", {1e-4, 1e-4, 0.0, 0.0, 0.0}},
      {"converging nozzle", {2e-4, 1e-4, 0.1, 0.01, 0.0}},
      {"diverging nozzle", {1e-4, 3e-4, 0.1, 0.01, 0.0}},
      {"short Fanno pipe", {1e-4, 1e-4, 1.0, 0.05, 0.001}}, // fL/D = 0.02
      {"Fanno pipe", {1e-4, 1e-4, 1.0, 0.01, 0.02}},
      {"long Fanno pipe", {1e-4, 1e-4, 500.0, 0.01, 0.02}},
      {"converging crack", {2e-4, 1e-4, 1.0, 0.01, 0.02}},
      {"diverging crack", {1e-4, 2e-4, 1.0, 0.01, 0.02}},
      {"diverging rough crack", {1e-4, 2e-4, 1.0, 0.01, 0.01}}};
  for (const auto &[name, geometry] : geometries) {
    for (const FlowMode mode : {FlowMode::consistent, FlowMode::paper}) {
      const bool ode = mode == FlowMode::consistent && geometry.darcyFriction > 0.0 &&
                       geometry.inletArea != geometry.outletArea;
      const Reference reference = referenceOf(geometry, gamma, mode);
      const ConduitCharacteristic table(geometry, gamma, mode);
      const double choked = blast::gas::conduitChoking(geometry, gamma, mode).massFlux;
      double previous = 0.0;
      // Reverse order: r falling from 1 - 1e-12 to 0, the flux must not fall.
      const std::vector<double> ratios = sweep(ode ? 16 : 64);
      for (auto it = ratios.rbegin(); it != ratios.rend(); ++it) {
        const double r = *it;
        const double exact = solveConduit(geometry, gamma, r, mode).massFlux;
        const double fast = table.evaluate(r).massFlux;
        const double expected = reference.flux(r);
        const double scale = std::max(expected, 1e-300);
        INFO(name << (mode == FlowMode::paper ? " paper" : " consistent") << " r = 1 - " << 1.0 - r
                  << std::setprecision(12) << " expected " << expected << " solver " << exact << " table "
                  << fast);
        CHECK(exact >= previous);
        previous = exact;
        // The closed-form paths converge X1 to ~1e-15 (measured <= 3e-15 relative). The ODE path
        // integrates to 1e-11 and its double-precision residual carries an absolute error of
        // ~2e-20 in ln(Pb/P0), i.e. 1e-20/(1 - r) relative in the flux (measured 1e-8 at 1 - 1e-12).
        // The reference's own error is below 1e-11 (next test case).
        const double tolerance = ode ? 1e-8 + 1e-19 / (1.0 - r) : 1e-13;
        CHECK(std::abs(exact - expected) / scale < tolerance);
        // The table: cubic Hermite on 128 intervals in u, measured <= 2e-7 relative (its first
        // interval, 1 - r ~ 1e-5); 1e-6 leaves 5x.
        CHECK(std::abs(fast - expected) / scale < 1e-6);
        CHECK(exact <= choked);
      }
    }
  }
}

TEST_CASE("conduit sweep: the reference integrator has converged", "[gas][conduit]") {
  Reference coarse = referenceOf({1e-4, 2e-4, 1.0, 0.01, 0.02}, 1.21, FlowMode::consistent);
  Reference fine = coarse;
  fine.steps = 2 * coarse.steps;
  fine.findChoking();
  for (const double r : {0.3, 0.9, 1.0 - 1e-6}) {
    // Halving the RK4 step changes the flux by O(h^4): below 1e-11 relative here.
    CHECK(coarse.flux(r) == Approx(fine.flux(r)).epsilon(1e-11));
  }
}
