// Isentropic, Fanno and generalized (area change + friction) flow relations against closed
// forms and published gas tables.
#include "blast/core/Error.h"
#include "blast/gas/FannoFlow.h"
#include "blast/gas/GeneralizedFlow.h"
#include "blast/gas/IsentropicFlow.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace isentropic = blast::gas::isentropic;
namespace fanno = blast::gas::fanno;
using blast::gas::Branch;
using blast::gas::ConduitGeometry;
using blast::gas::integrateGeneralizedFlow;

TEST_CASE("isentropic relations: closed values and gas tables", "[gas][flow]") {
  // Exact at M = 2, gamma = 1.4: T/T0 = 1/1.8, A/A* = (1/2)(1.8/1.2)^3 = 1.6875.
  CHECK(isentropic::temperatureRatio(2.0, 1.4) == Approx(1.0 / 1.8).epsilon(1e-15));
  CHECK(isentropic::areaRatio(2.0, 1.4) == Approx(1.6875).epsilon(1e-14));
  CHECK(isentropic::areaRatio(1.0, 1.4) == Approx(1.0).epsilon(1e-15));
  // NACA Report 1135, Table I (gamma = 1.4), 4-5 significant digits: tolerance half a unit of the last digit.
  CHECK(isentropic::pressureRatio(2.0, 1.4) == Approx(0.12780).margin(5e-6));
  CHECK(isentropic::densityRatio(2.0, 1.4) == Approx(0.23005).margin(5e-6));
  CHECK(isentropic::pressureRatio(0.5, 1.4) == Approx(0.84302).margin(5e-6));
  CHECK(isentropic::areaRatio(0.5, 1.4) == Approx(1.33984).margin(5e-6));
  CHECK(isentropic::pressureRatio(1.0, 1.4) == Approx(0.528282).margin(5e-7));
  CHECK(isentropic::massFluxParameter(1.0, 1.4) == Approx(std::pow(2.0 / 2.4, 3.0)).epsilon(1e-15));
}

TEST_CASE("isentropic inverses on both branches", "[gas][flow]") {
  for (double gamma : {1.1, 1.25, 1.4, 5.0 / 3.0, 3.0}) {
    for (double mach : {1e-4, 0.01, 0.3, 0.7, 0.999, 1.001, 1.5, 3.0, 8.0}) {
      INFO("gamma=" << gamma << " M=" << mach);
      const Branch branch = mach < 1.0 ? Branch::subsonic : Branch::supersonic;
      // Bracketed to 50 bits; near M = 1, dA/dM -> 0 so the inverse loses half the digits: 1e-7 there.
      const double tolerance = std::abs(mach - 1.0) < 0.01 ? 1e-7 : 1e-12;
      CHECK(isentropic::machFromAreaRatio(isentropic::areaRatio(mach, gamma), gamma, branch) ==
            Approx(mach).epsilon(tolerance));
      // P/P0 = 1 - gamma M^2/2 + ... carries (gamma/(gamma-1) + 2) ulp of round-off from the
      // power, so it holds M only to that / (gamma M^2) at small M.
      const double conditioning = 2.2e-16 * (gamma / (gamma - 1.0) + 2.0) / (gamma * mach * mach);
      CHECK(isentropic::machFromPressureRatio(isentropic::pressureRatio(mach, gamma), gamma) ==
            Approx(mach).epsilon(std::max(1e-11, conditioning)));
    }
  }
  CHECK(isentropic::machFromAreaRatio(1.0, 1.4, Branch::supersonic) == 1.0);
  CHECK_THROWS_AS(isentropic::machFromAreaRatio(0.9, 1.4, Branch::subsonic), blast::Error);
  CHECK_THROWS_AS(isentropic::machFromPressureRatio(1.2, 1.4), blast::Error);
  CHECK_THROWS_AS(isentropic::pressureRatio(0.5, 1.0), blast::Error);
}

TEST_CASE("Fanno relations: the standard check value and gas tables", "[gas][flow]") {
  // Standard tables (NACA Report 1135): fL*/D = 1.0691 at M = 0.5, gamma = 1.4 (4 decimals).
  CHECK(fanno::frictionParameter(0.5, 1.4) == Approx(1.0691).margin(5e-5));
  // Fanno table (gamma = 1.4), M = 2: 4fL*/D (Fanning) = fL*/D (Darcy) = 0.30500; T/T* = 2/3;
  // P/P* = 0.40825; rho/rho* = 0.61237; P0/P0* = 1.6875; M -> inf: 0.82151.
  CHECK(fanno::frictionParameter(2.0, 1.4) == Approx(0.30500).margin(5e-6));
  CHECK(fanno::temperatureRatio(2.0, 1.4) == Approx(2.0 / 3.0).epsilon(1e-15));
  CHECK(fanno::pressureRatio(2.0, 1.4) == Approx(0.40825).margin(5e-6));
  CHECK(fanno::densityRatio(2.0, 1.4) == Approx(0.61237).margin(5e-6));
  CHECK(fanno::stagnationPressureRatio(2.0, 1.4) == Approx(1.6875).epsilon(1e-14));
  CHECK(fanno::maxSupersonicFrictionParameter(1.4) == Approx(0.82151).margin(5e-6));
  CHECK(fanno::frictionParameter(1.0, 1.4) == Approx(0.0).margin(1e-16));
  // P0/P0* equals the isentropic A/A* at every M (both are mass flux at the same T0).
  for (double mach : {0.1, 0.5, 0.9, 1.3, 2.5}) {
    CHECK(fanno::stagnationPressureRatio(mach, 1.3) ==
          Approx(isentropic::areaRatio(mach, 1.3)).epsilon(1e-13));
  }
}

TEST_CASE("Fanno inverse and outlet Mach (Eq. 28)", "[gas][flow]") {
  for (double gamma : {1.2, 1.4, 5.0 / 3.0}) {
    for (double mach : {1e-3, 0.05, 0.4, 0.9, 1.2, 2.0, 6.0}) {
      INFO("gamma=" << gamma << " M=" << mach);
      const Branch branch = mach < 1.0 ? Branch::subsonic : Branch::supersonic;
      // 50-bit bracket; fL*/D is flat as M -> inf (supersonic limit), costing digits at M = 6.
      CHECK(fanno::machFromFrictionParameter(fanno::frictionParameter(mach, gamma), gamma, branch) ==
            Approx(mach).epsilon(mach > 5 ? 1e-9 : 1e-11));
    }
  }
  const double fld = fanno::frictionParameter(0.3, 1.4) - fanno::frictionParameter(0.6, 1.4);
  const auto outlet = fanno::outletMach(0.3, fld, 1.4);
  CHECK_FALSE(outlet.choked);
  CHECK(outlet.mach == Approx(0.6).epsilon(1e-12));
  const auto choked = fanno::outletMach(0.3, 1.01 * fanno::frictionParameter(0.3, 1.4), 1.4);
  CHECK(choked.choked);
  CHECK(choked.mach == 1.0);
  const auto supersonic = fanno::outletMach(2.0, 0.1, 1.4);
  CHECK(supersonic.mach < 2.0);
  CHECK(supersonic.mach > 1.0);
  CHECK(fanno::outletMach(0.5, 0.0, 1.4).mach == 0.5);
  CHECK_THROWS_AS(fanno::machFromFrictionParameter(0.9, 1.4, Branch::supersonic), blast::Error);
}

TEST_CASE("generalized flow without friction reproduces the area-Mach relation", "[gas][flow]") {
  const double gamma = 1.3;
  struct Case {
    double inletMach, areaRatio;
  };
  for (const Case c : {Case{0.3, 0.6}, Case{0.3, 2.5}, Case{0.05, 0.2}, Case{1.5, 2.0}, Case{2.5, 0.8}}) {
    INFO("M1=" << c.inletMach << " A2/A1=" << c.areaRatio);
    const ConduitGeometry duct{1e-3, 1e-3 * c.areaRatio, 0.5, 0.03, 0.0};
    const auto flow = integrateGeneralizedFlow(duct, gamma, c.inletMach);
    const Branch branch = c.inletMach < 1.0 ? Branch::subsonic : Branch::supersonic;
    const double exact =
        isentropic::machFromAreaRatio(c.areaRatio * isentropic::areaRatio(c.inletMach, gamma), gamma, branch);
    REQUIRE_FALSE(flow.choked);
    // Integrator tolerance 1e-11 on ln M^2 per step; the brief asks for 1e-8.
    CHECK(flow.outletMach == Approx(exact).epsilon(1e-8));
    const double isentropicPressure =
        isentropic::pressureRatio(exact, gamma) / isentropic::pressureRatio(c.inletMach, gamma);
    CHECK(flow.pressureRatio == Approx(isentropicPressure).epsilon(1e-8));
  }
}

TEST_CASE("generalized flow at constant area reproduces Fanno Eq. (28)", "[gas][flow]") {
  const double gamma = 1.4;
  for (double inletMach : {0.05, 0.3, 0.7, 1.8}) {
    INFO("M1=" << inletMach);
    const double diameter = 0.02;
    const double friction = 0.03;
    // Half the choking length.
    const double length = 0.5 * fanno::frictionParameter(inletMach, gamma) * diameter / friction;
    const ConduitGeometry duct{3e-4, 3e-4, length, diameter, friction};
    const auto flow = integrateGeneralizedFlow(duct, gamma, inletMach);
    const auto exact = fanno::outletMach(inletMach, friction * length / diameter, gamma);
    REQUIRE_FALSE(flow.choked);
    CHECK(flow.outletMach == Approx(exact.mach).epsilon(1e-8));
    CHECK(flow.pressureRatio ==
          Approx(fanno::pressureRatio(exact.mach, gamma) / fanno::pressureRatio(inletMach, gamma))
              .epsilon(1e-8));
    CHECK(flow.temperatureRatio ==
          Approx(fanno::temperatureRatio(exact.mach, gamma) / fanno::temperatureRatio(inletMach, gamma))
              .epsilon(1e-8)); // follows M2's 1e-8
  }
}

TEST_CASE("generalized flow detects choking at the Fanno length", "[gas][flow]") {
  const double gamma = 1.4;
  const double inletMach = 0.4;
  const double diameter = 0.01;
  const double friction = 0.02;
  const double chokingLength = fanno::frictionParameter(inletMach, gamma) * diameter / friction;
  const ConduitGeometry duct{1e-4, 1e-4, 2.0 * chokingLength, diameter, friction};
  const auto flow = integrateGeneralizedFlow(duct, gamma, inletMach);
  REQUIRE(flow.choked);
  CHECK(flow.outletMach == 1.0);
  // Stopping at |1 - M^2| < 1e-7 leaves (1e-7)^2 / (2 fL*/D slope) of the length: far below 1e-6.
  CHECK(flow.chokePosition == Approx(chokingLength).epsilon(1e-6));
  // Converging duct without friction choking where A = A*.
  const double throat = 1e-4 / isentropic::areaRatio(0.3, gamma);
  const ConduitGeometry nozzle{1e-4, 0.5 * throat, 1.0, 0.01, 0.0};
  const auto nozzleFlow = integrateGeneralizedFlow(nozzle, gamma, 0.3);
  REQUIRE(nozzleFlow.choked);
  const double throatPosition = (1e-4 - throat) / (1e-4 - 0.5 * throat);
  CHECK(nozzleFlow.chokePosition == Approx(throatPosition).epsilon(1e-6));
}

TEST_CASE("generalized flow converges with its tolerance", "[gas][flow]") {
  const double gamma = 1.4;
  const double inletMach = 0.5;
  const double diameter = 0.02;
  const double friction = 0.025;
  const double length = 0.9 * fanno::frictionParameter(inletMach, gamma) * diameter / friction;
  const ConduitGeometry duct{2e-4, 2e-4, length, diameter, friction};
  const double exact = fanno::outletMach(inletMach, friction * length / diameter, gamma).mach;
  std::vector<double> errors;
  for (double tolerance : {1e-4, 1e-6, 1e-8, 1e-10}) {
    const auto flow = integrateGeneralizedFlow(duct, gamma, inletMach, tolerance);
    errors.push_back(std::abs(flow.outletMach - exact) / exact);
    // A well-behaved controlled integrator keeps the global error within ~100x its local tolerance here.
    CHECK(errors.back() < 100.0 * tolerance);
  }
  CHECK(errors.back() < errors.front() * 1e-3);
}

TEST_CASE("backward integration from a sonic outlet finds the choking inlet Mach", "[gas][flow]") {
  const double gamma = 1.4;
  // Constant area: the inlet Mach with fL*/D = fL/D.
  const ConduitGeometry pipe{1e-4, 1e-4, 2.0, 0.01, 0.02};
  const auto fannoInlet = blast::gas::sonicOutletInletMach(pipe, gamma);
  REQUIRE(fannoInlet);
  // Starting 1e-10 L before the singular outlet on its asymptote; integrator tolerance 1e-11.
  CHECK(*fannoInlet == Approx(fanno::machFromFrictionParameter(4.0, gamma, Branch::subsonic)).epsilon(1e-8));
  // No friction, converging: the inlet Mach with A1/A* = A1/A2.
  const ConduitGeometry nozzle{3e-4, 1e-4, 0.2, 0.01, 0.0};
  const auto nozzleInlet = blast::gas::sonicOutletInletMach(nozzle, gamma);
  REQUIRE(nozzleInlet);
  CHECK(*nozzleInlet == Approx(isentropic::machFromAreaRatio(3.0, gamma, Branch::subsonic)).epsilon(1e-8));
  // Diverging without friction: no subsonic flow is sonic at the outlet.
  CHECK_FALSE(blast::gas::sonicOutletInletMach(ConduitGeometry{1e-4, 2e-4, 0.2, 0.01, 0.0}, gamma));
}
