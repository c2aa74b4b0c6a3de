// Conduit solver and its tabulated characteristic: closed-form nozzle and Fanno pipe fluxes,
// choking, supersonic exits, paper vs consistent modes, slopes, and robustness over all r.
#include "blast/core/Error.h"
#include "blast/gas/ConduitCharacteristic.h"
#include "blast/gas/ConduitSolver.h"
#include "blast/gas/FannoFlow.h"
#include "blast/gas/IsentropicFlow.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

using blast::gas::Branch;
using blast::gas::ConduitCharacteristic;
using blast::gas::conduitChoking;
using blast::gas::ConduitGeometry;
using blast::gas::FlowMode;
using blast::gas::solveConduit;
namespace isentropic = blast::gas::isentropic;
namespace fanno = blast::gas::fanno;

namespace {

double sonicFlux(double gamma) {
  return std::pow(2.0 / (gamma + 1.0), (gamma + 1.0) / (2.0 * (gamma - 1.0)));
}

// Isentropic orifice (e.g. Anderson, Modern Compressible Flow, Eq. 5.21 rearranged):
// mdot / (A rho0 c0) = sqrt(2/(g-1) (r^(2/g) - r^((g+1)/g))).
double orificeFlux(double r, double gamma) {
  return std::sqrt(2.0 / (gamma - 1.0) * (std::pow(r, 2.0 / gamma) - std::pow(r, (gamma + 1.0) / gamma)));
}

struct NamedGeometry {
  std::string name;
  ConduitGeometry geometry;
};

// One of each solver path: orifice, converging/diverging nozzle, Fanno pipe, both effects.
std::vector<NamedGeometry> sampleGeometries() {
  return {{"orifice", {1e-4, 1e-4, 0.0, 0.0, 0.0}},
          {"converging nozzle", {2e-4, 1e-4, 0.1, 0.01, 0.0}},
          {"diverging nozzle", {1e-4, 3e-4, 0.1, 0.01, 0.0}},
          {"Fanno pipe", {1e-4, 1e-4, 1.0, 0.01, 0.02}},
          {"long Fanno pipe", {1e-4, 1e-4, 500.0, 0.01, 0.02}},
          {"converging crack", {2e-4, 1e-4, 1.0, 0.01, 0.02}},
          {"diverging crack", {1e-4, 2e-4, 1.0, 0.01, 0.02}},
          {"diverging vent", {1e-4, 4e-4, 0.05, 0.01, 0.01}},
          // Drive -2/A dA/dx + gamma f/D negative at the inlet, positive at the outlet.
          {"diverging rough crack", {1e-4, 2e-4, 1.0, 0.01, 0.01}}};
}

} // namespace

TEST_CASE("conduit: an orifice passes the isentropic orifice flux", "[gas][conduit]") {
  for (double gamma : {1.2, 1.4, 5.0 / 3.0}) {
    const ConduitGeometry orifice{1e-4, 1e-4, 0.0, 0.0, 0.0};
    const double critical = isentropic::pressureRatio(1.0, gamma);
    for (double r : {0.999999, 0.99, 0.9, 0.7, critical + 1e-6}) {
      INFO("gamma=" << gamma << " r=" << r);
      const auto s = solveConduit(orifice, gamma, r, FlowMode::consistent);
      CHECK_FALSE(s.choked);
      // Closed form vs the area-Mach path: round-off and the 50-bit bracket, except that the
      // closed form itself cancels to eps / (1 - r) near r = 1.
      CHECK(s.massFlux == Approx(orificeFlux(r, gamma)).epsilon(std::max(1e-11, 1e-15 / (1.0 - r))));
      CHECK(s.exitPressureRatio == r);
    }
    const auto choked = solveConduit(orifice, gamma, 0.3, FlowMode::consistent);
    CHECK(choked.choked);
    CHECK(choked.massFlux == Approx(sonicFlux(gamma)).epsilon(1e-14));
    CHECK(choked.machOut == 1.0);
    CHECK(choked.exitPressureRatio == Approx(critical).epsilon(1e-14));
  }
}

TEST_CASE("conduit: a converging nozzle chokes at the closed-form flux", "[gas][conduit]") {
  const double gamma = 1.4;
  const ConduitGeometry nozzle{2e-4, 1e-4, 0.1, 0.01, 0.0};
  const auto choking = conduitChoking(nozzle, gamma, FlowMode::consistent);
  // Phi is based on the inlet area: the throat (outlet) carries Phi* A2/A1.
  CHECK(choking.massFlux == Approx(0.5 * sonicFlux(gamma)).epsilon(1e-13));
  CHECK(choking.backPressureRatio == Approx(isentropic::pressureRatio(1.0, gamma)).epsilon(1e-14));
  CHECK(choking.inletMach ==
        Approx(isentropic::machFromAreaRatio(2.0, gamma, Branch::subsonic)).epsilon(1e-13));
  for (double r : {0.0, 0.2, 0.5}) {
    const auto s = solveConduit(nozzle, gamma, r, FlowMode::consistent);
    CHECK(s.choked);
    CHECK(s.massFluxSlope == 0.0);
    CHECK(s.exitPressureRatio >= r);
  }
  // Subsonic: the exit is the orifice of area A2 at pressure r.
  const auto s = solveConduit(nozzle, gamma, 0.8, FlowMode::consistent);
  CHECK(s.massFlux == Approx(0.5 * orificeFlux(0.8, gamma)).epsilon(1e-11));
}

TEST_CASE("conduit: a diverging nozzle chokes at its inlet and has a supersonic exit", "[gas][conduit]") {
  const double gamma = 1.4;
  const double areaRatio = 3.0;
  const ConduitGeometry nozzle{1e-4, areaRatio * 1e-4, 0.1, 0.01, 0.0};
  const auto choking = conduitChoking(nozzle, gamma, FlowMode::consistent);
  const double subsonicExit = isentropic::machFromAreaRatio(areaRatio, gamma, Branch::subsonic);
  const double supersonicExit = isentropic::machFromAreaRatio(areaRatio, gamma, Branch::supersonic);
  CHECK(choking.inletMach == 1.0);
  CHECK(choking.massFlux == Approx(sonicFlux(gamma)).epsilon(1e-14));
  CHECK(choking.backPressureRatio == Approx(isentropic::pressureRatio(subsonicExit, gamma)).epsilon(1e-12));
  CHECK(choking.supersonicExitPressureRatio ==
        Approx(isentropic::pressureRatio(supersonicExit, gamma)).epsilon(1e-12));
  // Below the supersonic design pressure: supersonic exit, exit pressure above Pb.
  const auto low =
      solveConduit(nozzle, gamma, 0.5 * choking.supersonicExitPressureRatio, FlowMode::consistent);
  CHECK(low.choked);
  CHECK(low.machOut == Approx(supersonicExit).epsilon(1e-12));
  CHECK(low.exitPressureRatio > 0.5 * choking.supersonicExitPressureRatio);
  // Between: a shock inside, subsonic exit at Pb, same choked flux.
  const double between = 0.5 * (choking.backPressureRatio + 0.6);
  const auto shocked = solveConduit(nozzle, gamma, between, FlowMode::consistent);
  CHECK(shocked.choked);
  CHECK(shocked.massFlux == Approx(sonicFlux(gamma)).epsilon(1e-14));
  CHECK(shocked.machOut < 1.0);
  CHECK(shocked.exitPressureRatio == between);
  // Subsonic throughout just above r_choke: the closed-form diffuser flux (area A2 at exit pressure r).
  const double r = 0.5 * (1.0 + choking.backPressureRatio);
  const auto sub = solveConduit(nozzle, gamma, r, FlowMode::consistent);
  CHECK_FALSE(sub.choked);
  CHECK(sub.massFlux == Approx(areaRatio * orificeFlux(r, gamma)).epsilon(1e-11));
}

TEST_CASE("conduit: a Fanno pipe chokes at the flux fixed by fL*/D", "[gas][conduit]") {
  const double gamma = 1.4;
  const ConduitGeometry pipe{1e-4, 1e-4, 2.0, 0.01, 0.02}; // fL/D = 4
  const auto choking = conduitChoking(pipe, gamma, FlowMode::consistent);
  CHECK(fanno::frictionParameter(choking.inletMach, gamma) == Approx(4.0).epsilon(1e-12));
  CHECK(choking.exitMach == 1.0);
  CHECK(choking.backPressureRatio == Approx(isentropic::pressureRatio(choking.inletMach, gamma) /
                                            fanno::pressureRatio(choking.inletMach, gamma))
                                         .epsilon(1e-12));
  // Subsonic: the exit Mach satisfies Eq. (28) for the solved inlet Mach.
  const auto s = solveConduit(pipe, gamma, 0.7, FlowMode::consistent);
  REQUIRE_FALSE(s.choked);
  CHECK(fanno::frictionParameter(s.machIn, gamma) - fanno::frictionParameter(s.machOut, gamma) ==
        Approx(4.0).epsilon(1e-10));
  CHECK(isentropic::pressureRatio(s.machIn, gamma) * fanno::pressureRatio(s.machOut, gamma) /
            fanno::pressureRatio(s.machIn, gamma) ==
        Approx(0.7).epsilon(1e-11));
}

TEST_CASE("conduit: the ODE path joins the closed forms continuously", "[gas][conduit]") {
  const double gamma = 1.3;
  // A nearly constant-area pipe (ODE) against the Fanno closed form: the area change of 1e-7
  // moves Phi by O(1e-7).
  const ConduitGeometry pipe{1e-4, 1e-4, 1.0, 0.01, 0.03};
  ConduitGeometry nearPipe = pipe;
  nearPipe.outletArea *= 1.0 + 1e-7;
  // A nozzle with negligible friction (fL/D = 1e-8) against the area-Mach closed form.
  const ConduitGeometry nozzle{2e-4, 1e-4, 0.1, 0.01, 0.0};
  ConduitGeometry nearNozzle = nozzle;
  nearNozzle.darcyFriction = 1e-9;
  for (double r : {0.2, 0.6, 0.9, 0.999}) {
    INFO("r=" << r);
    CHECK(solveConduit(nearPipe, gamma, r, FlowMode::consistent).massFlux ==
          Approx(solveConduit(pipe, gamma, r, FlowMode::consistent).massFlux).epsilon(1e-6));
    CHECK(solveConduit(nearNozzle, gamma, r, FlowMode::consistent).massFlux ==
          Approx(solveConduit(nozzle, gamma, r, FlowMode::consistent).massFlux).epsilon(1e-6));
  }
}

TEST_CASE("conduit: paper and consistent modes agree and differ where docs/physics.md says",
          "[gas][conduit]") {
  const double gamma = 1.4;
  // Constant area with friction: Section 3.4 as printed is Fanno flow, hence exact.
  const ConduitGeometry pipe{1e-4, 1e-4, 1.0, 0.01, 0.02};
  for (double r : {0.1, 0.5, 0.9}) {
    const auto a = solveConduit(pipe, gamma, r, FlowMode::consistent);
    const auto b = solveConduit(pipe, gamma, r, FlowMode::paper);
    CHECK(a.massFlux == b.massFlux);
    CHECK(a.machOut == b.machOut);
  }
  // Area change without friction: (28) with f = 0 gives M2 = M1, so the paper sees an orifice
  // of the inlet area whatever the outlet.
  const ConduitGeometry nozzle{2e-4, 1e-4, 0.1, 0.01, 0.0};
  const auto paper = solveConduit(nozzle, gamma, 0.8, FlowMode::paper);
  CHECK(paper.machOut == Approx(paper.machIn).epsilon(1e-14));
  CHECK(paper.massFlux == Approx(orificeFlux(0.8, gamma)).epsilon(1e-11));
  const auto consistent = solveConduit(nozzle, gamma, 0.8, FlowMode::consistent);
  CHECK(consistent.massFlux == Approx(0.5 * paper.massFlux).epsilon(1e-11));
  CHECK(conduitChoking(nozzle, gamma, FlowMode::paper).massFlux ==
        Approx(2.0 * conduitChoking(nozzle, gamma, FlowMode::consistent).massFlux).epsilon(1e-13));
}

TEST_CASE("conduit: the flux slope matches a finite difference", "[gas][conduit]") {
  const double gamma = 1.4;
  for (const auto &[name, geometry] : sampleGeometries()) {
    const auto choking = conduitChoking(geometry, gamma, FlowMode::consistent);
    for (double fraction : {0.2, 0.5, 0.9}) {
      const double r = choking.backPressureRatio + fraction * (1.0 - choking.backPressureRatio);
      INFO(name << " r=" << r);
      const double h = 1e-6;
      const double fd = (solveConduit(geometry, gamma, r + h, FlowMode::consistent).massFlux -
                         solveConduit(geometry, gamma, r - h, FlowMode::consistent).massFlux) /
                        (2 * h);
      const auto s = solveConduit(geometry, gamma, r, FlowMode::consistent);
      // Central difference over 2e-6: truncation ~1e-9; the ODE paths carry integrator noise
      // (tolerance 1e-11 / 1e-6) and an FD slope of their own: 1e-4 there.
      CHECK(s.massFluxSlope == Approx(fd).epsilon(1e-4));
      CHECK(s.massFluxRootSlope == Approx(-2.0 * std::sqrt(1.0 - r) * fd).epsilon(1e-4));
    }
  }
}

TEST_CASE("conduit: every back pressure gives finite, monotone results", "[gas][conduit]") {
  for (double gamma : {1.1, 1.4, 5.0 / 3.0}) {
    for (const auto &[name, geometry] : sampleGeometries()) {
      for (FlowMode mode : {FlowMode::consistent, FlowMode::paper}) {
        double previous = std::numeric_limits<double>::infinity();
        for (int i = 0; i <= 200; ++i) {
          const double r = i / 200.0;
          INFO(name << " gamma=" << gamma << " r=" << r);
          const auto s = solveConduit(geometry, gamma, r, mode);
          REQUIRE(std::isfinite(s.massFlux));
          REQUIRE(std::isfinite(s.massFluxSlope));
          REQUIRE(std::isfinite(s.machIn));
          REQUIRE(std::isfinite(s.machOut));
          REQUIRE(std::isfinite(s.exitPressureRatio));
          CHECK(s.massFlux >= 0.0);
          CHECK(s.massFluxSlope <= 0.0);
          // The exit stays at or above Pb except for an over-expanded supersonic jet.
          CHECK((s.exitPressureRatio >= r || s.machOut > 1.0));
          // Monotone non-increasing in r up to round-off of the root finding (1e-13).
          CHECK(s.massFlux <= previous * (1.0 + 1e-13));
          previous = s.massFlux;
        }
      }
    }
  }
}

TEST_CASE("conduit: no flow when closed, reversed or at equal pressures", "[gas][conduit]") {
  const ConduitGeometry closed{0.0, 1e-4, 1.0, 0.01, 0.02};
  CHECK(closed.closed());
  CHECK(solveConduit(closed, 1.4, 0.1, FlowMode::consistent).massFlux == 0.0);
  const ConduitGeometry noDiameter{1e-4, 1e-4, 1.0, 0.0, 0.02};
  CHECK(noDiameter.closed());
  const ConduitGeometry open{1e-4, 2e-4, 1.0, 0.01, 0.02};
  CHECK_FALSE(open.closed());
  for (double r : {1.0, 1.5, std::numeric_limits<double>::infinity()}) {
    const auto s = solveConduit(open, 1.4, r, FlowMode::consistent);
    CHECK(s.massFlux == 0.0);
    CHECK(s.massFluxSlope == 0.0);
  }
  CHECK(solveConduit(open, 1.4, -0.5, FlowMode::consistent).massFlux ==
        solveConduit(open, 1.4, 0.0, FlowMode::consistent).massFlux);
  CHECK_THROWS_AS(solveConduit(open, 1.4, std::nan(""), FlowMode::consistent), blast::SolverError);
  const ConduitGeometry reversed = open.reversed();
  CHECK(reversed.inletArea == open.outletArea);
  CHECK(reversed.outletArea == open.inletArea);
  CHECK(ConduitCharacteristic(closed, 1.4, FlowMode::consistent).evaluate(0.2).massFlux == 0.0);
}

TEST_CASE("conduit characteristic: interpolation error and monotonicity", "[gas][conduit]") {
  const double gamma = 1.35;
  for (const auto &[name, geometry] : sampleGeometries()) {
    for (FlowMode mode : {FlowMode::consistent, FlowMode::paper}) {
      const ConduitCharacteristic table(geometry, gamma, mode);
      double previous = std::numeric_limits<double>::infinity();
      for (int i = 0; i <= 20000; ++i) {
        const auto fast = table.evaluate(i / 20000.0);
        INFO(name << " r=" << i / 20000.0);
        CHECK(fast.massFlux <= previous);
        CHECK(fast.massFluxSlope <= 0.0);
        previous = fast.massFlux;
      }
      double worst = 0.0;
      for (int i = 0; i <= 199; ++i) {
        const double r = i / 199.0 - 1e-9 * (i % 7); // off the table nodes
        const auto fast = table.evaluate(r);
        const auto exact = solveConduit(geometry, gamma, r, mode);
        INFO(name << " r=" << r);
        CHECK(fast.choked == exact.choked);
        if (r < 1.0 - 1e-6) {
          worst = std::max(worst, std::abs(fast.massFlux - exact.massFlux) / exact.massFlux);
        }
        // Next to r = 1 the ODE-path solves themselves lose relative digits (~1e-15 / (1 - r)):
        // there only an absolute bound on the (vanishing) flux is meaningful.
        CHECK(std::abs(fast.massFlux - exact.massFlux) < 1e-7 * table.choking().massFlux);
        // Mach numbers interpolate by PCHIP from values only: ~h^3.
        CHECK(fast.machIn == Approx(exact.machIn).epsilon(1e-4).margin(1e-7));
        CHECK(fast.machOut == Approx(exact.machOut).epsilon(1e-4).margin(1e-7));
      }
      INFO(name << " worst relative flux error " << worst);
      // Cubic Hermite with exact slopes on 128 intervals in u: O(h^4); measured <= 3e-8 over
      // these geometries, the bound leaves 30x for other gammas and the slope limiter.
      CHECK(worst < 1e-6);
    }
  }
}
