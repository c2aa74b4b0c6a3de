// The coupling hooks of the gas network: a network that grows while it runs (chambers, conduits,
// bodies added between advanceTo calls), external volumes with their P dV work, geometry changes,
// conduits opened and closed, restarts. Against closed forms, conservation to round-off and the
// same network built whole from the start.
#include "JacobianCheck.h"
#include "blast/core/Error.h"
#include "blast/gas/ChamberNetwork.h"
#include "blast/gas/IdealGas.h"
#include "blast/gas/NetworkIntegrator.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

using namespace blast::gas;
using Catch::Matchers::WithinRel;

namespace {
constexpr double kGamma = 1.4;
constexpr double kGasConstant = 287.0;

std::shared_ptr<const EquationOfState> air() {
  return std::make_shared<IdealGas>(kGamma, kGasConstant);
}

ConduitGeometry duct(double area, double length = 0.01, double friction = 0.0) {
  ConduitGeometry g;
  g.inletArea = area;
  g.outletArea = area;
  g.length = length;
  g.hydraulicDiameter = circularHydraulicDiameter(area);
  g.darcyFriction = friction;
  return g;
}

ChamberSpec vesselSpec(const std::string &name, double volume, double pressure, double temperature = 300.0) {
  ChamberSpec spec;
  spec.name = name;
  spec.volume = volume;
  spec.pressure = pressure;
  spec.temperature = temperature;
  return spec;
}

ChamberSpec reservoirSpec(double pressure) {
  ChamberSpec spec;
  spec.name = "outside";
  spec.reservoir = true;
  spec.pressure = pressure;
  return spec;
}

ConduitSpec conduitSpec(int from, int to, const ConduitGeometry &g) {
  ConduitSpec spec;
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "k" + std::to_string(...).
  spec.name = std::string("k").append(std::to_string(from)).append("-").append(std::to_string(to));
  spec.from = from;
  spec.to = to;
  spec.geometry = g;
  return spec;
}

IntegratorOptions tight() {
  IntegratorOptions o;
  o.relativeTolerance = 1e-10;
  o.absoluteTolerance = 1e-12;
  return o;
}

// The grown network of the growth test: a charged borehole from which cracks open one after the
// other. Chamber k (k >= 1) and the conduit (k-1 -> k) appear at time k * kOpening; chamber 3 is
// a crack chamber whose volume the solid sets (it grows at kCrackRate once connected); a bypass
// (0 -> 2) appears between existing chambers at 2.5 kOpening; the last chamber vents to the
// atmosphere (a reservoir added during the run) at 5.5 kOpening.
constexpr int kCracks = 5;
constexpr double kOpening = 2e-4;   // s
constexpr double kCrackRate = 3e-2; // m^3/s: the crack chamber grows by ~50 %
constexpr int kCrackChamber = 3;

ChamberSpec crackChamber(int k) {
  return vesselSpec("crack" + std::to_string(k), 2e-4 * (1.0 + 0.3 * k), 1e5, 300.0);
}
ConduitGeometry crackDuct(int k) {
  return duct(1e-5 * (1.0 + 0.2 * k), 0.02, 0.03);
}
VolumeLaw lawOf(int k) {
  return k == kCrackChamber ? VolumeLaw::external : VolumeLaw::constant;
}

// Largest relative difference between the chambers' masses and energies of two states.
double largestDifference(const ChamberNetwork &a, std::span<const double> ya, const ChamberNetwork &b,
                         std::span<const double> yb) {
  double worst = 0.0;
  for (int i = 0; i < a.chamberCount(); ++i) {
    const int j = b.findChamber(a.chamber(i).name);
    REQUIRE(j >= 0);
    if (a.chamberSlot(i) < 0) {
      continue;
    }
    const auto sa = static_cast<std::size_t>(a.chamberSlot(i));
    const auto sb = static_cast<std::size_t>(b.chamberSlot(j));
    worst = std::max(worst, std::fabs(ya[sa] - yb[sb]) / std::fabs(yb[sb]));
    worst = std::max(worst, std::fabs(ya[sa + 1] - yb[sb + 1]) / std::fabs(yb[sb + 1]));
  }
  return worst;
}
} // namespace

TEST_CASE("A network grown chamber by chamber and conduit by conduit conserves mass and energy to "
          "round-off and matches the network built whole",
          "[gas][network][growth][conservation]") {
  // Built whole: every chamber and conduit from the start, each conduit closed until its time.
  // A closed conduit carries nothing and an isolated chamber of constant volume keeps its state
  // exactly, so the two networks describe the same flow.
  ChamberNetwork whole(air(), FlowMode::consistent);
  whole.addChamber(vesselSpec("hole", 1e-3, 5e6, 2000.0));
  for (int k = 1; k <= kCracks; ++k) {
    whole.addChamber(crackChamber(k), lawOf(k));
  }
  const int wholeOutside = whole.addChamber(reservoirSpec(2e4));
  for (int k = 1; k <= kCracks; ++k) {
    whole.setConduitOpen(whole.addConduit(conduitSpec(k - 1, k, crackDuct(k))), false);
  }
  const int bypass = whole.addConduit(conduitSpec(0, 2, crackDuct(0)));
  whole.setConduitOpen(bypass, false);
  const int vent = whole.addConduit(conduitSpec(kCracks, wholeOutside, crackDuct(1)));
  whole.setConduitOpen(vent, false);

  ChamberNetwork grown(air(), FlowMode::consistent);
  grown.addChamber(vesselSpec("hole", 1e-3, 5e6, 2000.0));

  NetworkIntegrator wholeRun(whole, tight());
  NetworkIntegrator grownRun(grown, tight());
  const NetworkBalance start = whole.balance(0.0, wholeRun.state());
  double expectedAdded = 0.0;
  auto advanceBoth = [&](double t) {
    wholeRun.advanceTo(t);
    grownRun.advanceTo(t);
  };
  auto checkBalance = [&] {
    const NetworkBalance b = grown.balance(grownRun.time(), grownRun.state());
    // Round-off: every flux leaves one entry and enters another (or a vented accumulator) within
    // one right-hand side, and a change copies the state; ~1e-16 per step over a few hundred steps.
    CHECK(b.massError() < 1e-13);
    CHECK(b.energyError() < 1e-13);
    // The added gas is the spec's pressure and temperature in the chamber's volume, computed the
    // same way (same density root, same volume) as the whole network's initial state.
    CHECK_THAT(b.addedMass, WithinRel(expectedAdded, 1e-15));
  };
  for (int k = 1; k <= kCracks; ++k) {
    const double t = k * kOpening;
    advanceBoth(t);
    whole.setConduitOpen(k - 1, true);
    if (k == kCrackChamber) {
      whole.setExternalVolume(k, t, crackChamber(k).volume, kCrackRate);
    }
    wholeRun.restart();

    const std::vector<double> before(grownRun.state().begin(), grownRun.state().end());
    const int chamber = grown.addChamber(crackChamber(k), lawOf(k));
    if (k == kCrackChamber) {
      grown.setExternalVolume(chamber, t, crackChamber(k).volume, kCrackRate);
    }
    grown.addConduit(conduitSpec(k - 1, chamber, crackDuct(k)));
    grownRun.restart();
    // Carried over exactly: the old entries are a prefix, the accumulators follow the new chamber.
    const auto after = grownRun.state();
    REQUIRE(after.size() == before.size() + 2);
    const std::size_t carried = before.size() - 3;
    CHECK(std::equal(before.begin(), before.begin() + static_cast<std::ptrdiff_t>(carried), after.begin()));
    CHECK(std::equal(before.end() - 3, before.end(), after.end() - 3));
    expectedAdded += whole.initialState()[static_cast<std::size_t>(whole.chamberSlot(k))];
    checkBalance();

    if (k == 2) {
      advanceBoth(2.5 * kOpening);
      whole.setConduitOpen(bypass, true);
      wholeRun.restart();
      grown.addConduit(conduitSpec(0, 2, crackDuct(0))); // between existing chambers: the pattern only
      grownRun.restart();
      checkBalance();
    }
  }
  advanceBoth(5.5 * kOpening);
  whole.setConduitOpen(vent, true);
  wholeRun.restart();
  const int outside = grown.addChamber(reservoirSpec(2e4));
  grown.addConduit(conduitSpec(kCracks, outside, crackDuct(1)));
  grownRun.restart();
  advanceBoth(5e-3);
  checkBalance();
  CHECK(grownRun.statistics().resizes == kCracks + 2);

  const NetworkBalance g = grown.balance(grownRun.time(), grownRun.state());
  const NetworkBalance w = whole.balance(wholeRun.time(), wholeRun.state());
  CHECK(g.ventedMass > 0.0);
  CHECK(g.work > 0.0); // the crack chamber grew
  // The grown network's initial gas is the borehole's alone; the rest was added.
  CHECK_THAT(g.initialMass + g.addedMass, WithinRel(start.initialMass, 1e-15));
  CHECK(w.massError() < 1e-13);
  CHECK(w.energyError() < 1e-13);
  // Same answer to the integration tolerance: the two runs take different steps (the whole
  // network's weighted error norm also counts its idle chambers; the grown one restarts at every
  // change), so they agree to the sum of both global errors, a small multiple of rtol = 1e-10:
  // 2e-9 measured here, and 2e-12 with rtol = 1e-12 (it scales with the tolerance, so it is no
  // error of the carry-over). 1e-8 leaves a margin of 4.
  CHECK(largestDifference(grown, grownRun.state(), whole, wholeRun.state()) < 1e-8);
  CHECK_THAT(g.ventedMass, WithinRel(w.ventedMass, 1e-8));
  CHECK_THAT(g.work, WithinRel(w.work, 1e-8));
}

TEST_CASE("A chamber whose volume comes from outside does P dV work along the isentrope",
          "[gas][network][coupling][closed-form]") {
  ChamberNetwork net(air(), FlowMode::consistent);
  const double v0 = 1e-3, p0 = 2e6;
  const int crack = net.addChamber(vesselSpec("crack", v0, p0, 800.0), VolumeLaw::external);
  net.setExternalVolume(crack, 0.0, v0, 0.5); // m^3/s: doubles in 2 ms
  NetworkIntegrator integrator(net, tight());
  const double u0 = integrator.state()[1];
  auto volumeAt = [&](double t, double t1) {
    return t <= t1 ? v0 + 0.5 * t : v0 + 0.5 * t1 - 0.2 * (t - t1);
  };
  auto check = [&](double volume) {
    const auto y = integrator.state();
    // Adiabatic reversible expansion of an ideal gas: U V^(gamma-1) is constant, and all the lost
    // energy is work. Tolerance: rtol 1e-10 over a few hundred steps.
    const double u = u0 * std::pow(v0 / volume, kGamma - 1.0);
    CHECK_THAT(y[1], WithinRel(u, 1e-8));
    const NetworkBalance b = net.balance(integrator.time(), y);
    CHECK_THAT(b.work, WithinRel(u0 - u, 1e-8));
    // The work is integrated with the energy, so the balance closes to round-off.
    CHECK(b.energyError() < 1e-14);
    CHECK(b.massError() == 0.0);
    CHECK_THAT(net.chamberState(crack, integrator.time(), y).volume, WithinRel(volume, 1e-15));
  };
  const double t1 = 2e-3;
  integrator.advanceTo(t1);
  check(volumeAt(t1, t1));
  // The solid continues the volume it gave (V continuous) with another rate: now compressed.
  net.setExternalVolume(crack, t1, volumeAt(t1, t1), -0.2);
  integrator.restart();
  integrator.advanceTo(5e-3);
  check(volumeAt(5e-3, t1));
  CHECK_THROWS_AS(net.setExternalVolume(crack, 5e-3, -1.0, 0.0), blast::Error);
}

TEST_CASE("A conduit geometry changed mid-run follows the piecewise choked blowdown",
          "[gas][network][coupling][closed-form]") {
  ChamberNetwork net(air(), FlowMode::consistent);
  const double volume = 0.01, area = 1e-4, p0 = 1e6, t0 = 300.0;
  const int v = net.addChamber(vesselSpec("vessel", volume, p0, t0));
  const int k = net.addConduit(conduitSpec(v, net.addChamber(reservoirSpec(100.0)), duct(area)));
  NetworkIntegrator integrator(net, tight());
  const double g = kGamma;
  const double phiStar = std::pow(2.0 / (g + 1.0), (g + 1.0) / (2.0 * (g - 1.0)));
  // Choked isentropic blowdown from (p_a, T_a) through area A: p = p_a x^(-2g/(g-1)),
  // x = 1 + (g-1)/2 t/tau, tau = V / (A c_a Phi*); self-similar, so it restarts from any state.
  auto blowdown = [&](double pa, double ta, double a, double dt) {
    const double tau = volume / (a * std::sqrt(g * kGasConstant * ta) * phiStar);
    return pa * std::pow(1.0 + 0.5 * (g - 1.0) * dt / tau, -2.0 * g / (g - 1.0));
  };
  const double t1 = 0.1;
  integrator.advanceTo(t1);
  const ChamberState s1 = net.chamberState(v, t1, integrator.state());
  CHECK_THAT(s1.pressure, WithinRel(blowdown(p0, t0, area, t1), 1e-7));
  net.setConduitGeometry(k, duct(0.4 * area)); // the crack narrows
  integrator.restart();
  integrator.advanceTo(0.4);
  // Tolerance: rtol 1e-10; the choked plateau of the conduit table is exact (as the uninterrupted
  // blowdown test).
  CHECK_THAT(net.chamberState(v, 0.4, integrator.state()).pressure,
             WithinRel(blowdown(s1.pressure, s1.temperature, 0.4 * area, 0.4 - t1), 1e-7));
  const NetworkBalance b = net.balance(integrator.time(), integrator.state());
  CHECK(b.massError() < 1e-13);
  CHECK(b.energyError() < 1e-13);
}

TEST_CASE("A conduit closed mid-run freezes its chambers exactly; reopened, they equalise",
          "[gas][network][coupling][conservation]") {
  ChamberNetwork net(air(), FlowMode::consistent);
  const int a = net.addChamber(vesselSpec("a", 0.002, 5e5, 400.0));
  const int b = net.addChamber(vesselSpec("b", 0.001, 1e5, 300.0));
  const int k = net.addConduit(conduitSpec(a, b, duct(2e-5, 0.05, 0.02)));
  NetworkIntegrator integrator(net, tight());
  const std::vector<double> y0(integrator.state().begin(), integrator.state().end());
  integrator.advanceTo(0.05);
  const std::vector<double> closedAt(integrator.state().begin(), integrator.state().end());
  CHECK(closedAt[0] < y0[0]); // gas has flowed
  net.setConduitOpen(k, false);
  integrator.restart();
  integrator.advanceTo(1.0);
  // Both right-hand sides vanish, so every stage and step reproduces the state bit for bit.
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK(integrator.state()[i] == closedAt[i]);
  }
  net.setConduitOpen(k, true);
  integrator.restart();
  integrator.advanceTo(6.0);
  const auto y = integrator.state();
  const ChamberState sa = net.chamberState(a, 6.0, y);
  const ChamberState sb = net.chamberState(b, 6.0, y);
  // Adiabatic ideal-gas vessels joined: U_total = P (Va + Vb) / (gamma - 1); equalised with a
  // time constant ~0.1 s, so to 1e-6 after 5 s (as the uninterrupted test).
  CHECK_THAT(sa.pressure, WithinRel((kGamma - 1.0) * (y0[1] + y0[3]) / 0.003, 1e-6));
  CHECK_THAT(sb.pressure, WithinRel(sa.pressure, 1e-6));
  CHECK_THAT(y[0] + y[2], WithinRel(y0[0] + y0[2], 1e-14));
  CHECK_THAT(y[1] + y[3], WithinRel(y0[1] + y0[3], 1e-14));
}

TEST_CASE("A restart without changes continues the same solution", "[gas][network][coupling]") {
  auto build = [](ChamberNetwork &net) {
    const int a = net.addChamber(vesselSpec("a", 0.002, 5e5, 400.0));
    const int b = net.addChamber(vesselSpec("b", 0.001, 1e5, 300.0));
    net.addConduit(conduitSpec(a, b, duct(2e-5, 0.05, 0.02)));
    net.addConduit(conduitSpec(b, net.addChamber(reservoirSpec(1e5)), duct(1e-5)));
  };
  ChamberNetwork once(air(), FlowMode::consistent);
  ChamberNetwork restarted(air(), FlowMode::consistent);
  build(once);
  build(restarted);
  NetworkIntegrator a(once, tight());
  NetworkIntegrator b(restarted, tight());
  a.advanceTo(0.3);
  for (int i = 1; i <= 6; ++i) {
    b.advanceTo(0.05 * i);
    b.restart();
  }
  // Nothing changed: the one-step method goes on as it is (no reset, no resize).
  CHECK(b.statistics().restarts == 0);
  CHECK(b.statistics().resizes == 0);
  // Tolerance: both at rtol 1e-10 on a contractive problem, with different step sequences: they
  // agree to a small multiple of rtol (1.2e-11 measured).
  CHECK(largestDifference(once, a.state(), restarted, b.state()) < 1e-9);
}

TEST_CASE("A moving body keeps its travel and velocity when the network grows around it",
          "[gas][network][growth][body]") {
  ChamberNetwork net(air(), FlowMode::consistent);
  const double v0 = 1e-3, area = 1e-3, travel = 1.0, p0 = 1e7, t0 = 1000.0;
  const int gun = net.addChamber(vesselSpec("gun", v0, p0, t0));
  BodySpec body;
  body.name = "shot";
  body.chamber = gun;
  body.mass = 1.0;
  body.boreArea = area;
  body.travel = travel;
  net.addBody(body);
  NetworkIntegrator integrator(net, tight());
  const double u0 = integrator.state()[1];
  integrator.advanceTo(2e-3);
  const std::vector<double> before(integrator.state().begin(), integrator.state().end());
  REQUIRE(before[static_cast<std::size_t>(net.bodySlot(0)) + 1] > 0.0); // moving
  // A separate vessel venting to the atmosphere joins the run.
  const int tank = net.addChamber(vesselSpec("tank", 1e-3, 3e5));
  net.addConduit(conduitSpec(tank, net.addChamber(reservoirSpec(1e5)), duct(1e-6)));
  integrator.restart();
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK(integrator.state()[i] == before[i]); // gun (m, U), shot (travel, velocity)
  }
  integrator.advanceTo(0.5);
  REQUIRE(integrator.events().size() == 1);
  // Ideal gas, no back pressure: W = U0 [1 - (V0/V1)^(gamma-1)], all kinetic energy (as the test
  // of an unchanged network). Tolerance: rtol 1e-10 plus the root location.
  const double work = u0 * (1.0 - std::pow(v0 / (v0 + area * travel), kGamma - 1.0));
  CHECK_THAT(net.bodyKineticEnergy(0, integrator.state()), WithinRel(work, 1e-6));
  const NetworkBalance b = net.balance(integrator.time(), integrator.state());
  CHECK(b.massError() < 1e-13);
  CHECK(b.energyError() < 1e-13);
  CHECK(b.ventedMass > 0.0);
}

TEST_CASE("A body added during the run starts at rest and gets its own exit event",
          "[gas][network][growth][body]") {
  ChamberNetwork net(air(), FlowMode::consistent);
  const int tank = net.addChamber(vesselSpec("tank", 1e-3, 3e5));
  net.addConduit(conduitSpec(tank, net.addChamber(reservoirSpec(1e5)), duct(1e-6)));
  NetworkIntegrator integrator(net, tight());
  integrator.advanceTo(1e-3);
  const int gun = net.addChamber(vesselSpec("gun", 1e-3, 1e7, 1000.0));
  BodySpec body;
  body.name = "shot";
  body.chamber = gun;
  body.mass = 1.0;
  body.boreArea = 1e-3;
  body.travel = 1.0;
  net.addBody(body);
  integrator.restart();
  const auto slot = static_cast<std::size_t>(net.bodySlot(0));
  CHECK(integrator.state()[slot] == 0.0);
  CHECK(integrator.state()[slot + 1] == 0.0);
  const double u0 = integrator.state()[static_cast<std::size_t>(net.chamberSlot(gun)) + 1];
  integrator.advanceTo(0.5);
  REQUIRE(integrator.events().size() == 1);
  CHECK(integrator.events()[0].name == "shot_exit");
  const double work = u0 * (1.0 - std::pow(1e-3 / 2e-3, kGamma - 1.0));
  CHECK_THAT(net.bodyKineticEnergy(0, integrator.state()), WithinRel(work, 1e-6));
  const NetworkBalance b = net.balance(integrator.time(), integrator.state());
  CHECK(b.energyError() < 1e-13);
}

TEST_CASE("The Jacobian pattern of a grown network is rebuilt and matches finite differences",
          "[gas][network][growth][jacobian]") {
  ChamberNetwork net(air(), FlowMode::consistent);
  const int a = net.addChamber(vesselSpec("a", 0.002, 4e5, 500.0));
  const int b = net.addChamber(vesselSpec("b", 0.001, 3.8e5, 300.0));
  net.addConduit(conduitSpec(a, b, duct(1e-5, 0.05, 0.03)));
  const std::size_t oldNonzeros = net.jacobianPattern().rowIndex.size();
  const auto version = net.structureVersion();
  const int c = net.addChamber(vesselSpec("c", 0.001, 1e5, 300.0));
  net.addConduit(conduitSpec(b, c, duct(2e-5)));
  net.addConduit(conduitSpec(c, net.addChamber(reservoirSpec(1.2e5)), duct(1e-5)));
  CHECK(net.structureVersion() != version);
  const SparsePattern &pattern = net.jacobianPattern();
  CHECK(pattern.size == net.stateSize());
  CHECK(pattern.rowIndex.size() > oldNonzeros);
  const auto y = net.initialState();
  blast::gas::testing::checkJacobian(net, y, 1e-4);
}

TEST_CASE("One evaluation observes every chamber and conduit as the per-item queries do",
          "[gas][network][observe]") {
  ChamberNetwork net(air(), FlowMode::consistent);
  const int a = net.addChamber(vesselSpec("a", 0.002, 4e5, 500.0));
  const int b = net.addChamber(vesselSpec("b", 0.001, 1e5, 300.0));
  net.addConduit(conduitSpec(a, b, duct(1e-5, 0.05, 0.03)));
  net.addConduit(conduitSpec(b, net.addChamber(reservoirSpec(1.2e5)), duct(1e-5)));
  const auto y = net.initialState();
  std::vector<ChamberState> chambers;
  std::vector<ConduitFlow> conduits;
  net.observe(0.0, y, chambers, conduits);
  REQUIRE(chambers.size() == 3);
  REQUIRE(conduits.size() == 2);
  const auto states = net.chamberStates(0.0, y);
  for (int i = 0; i < 3; ++i) {
    CHECK(chambers[static_cast<std::size_t>(i)].pressure == net.chamberState(i, 0.0, y).pressure);
    CHECK(states[static_cast<std::size_t>(i)].temperature == net.chamberState(i, 0.0, y).temperature);
  }
  for (int k = 0; k < 2; ++k) {
    CHECK(conduits[static_cast<std::size_t>(k)].massFlow == net.conduitFlow(k, 0.0, y).massFlow);
  }
  CHECK(net.findChamber("b") == b);
  CHECK(net.findChamber("nowhere") == -1);
  CHECK_THROWS_AS(net.addChamber(vesselSpec("a", 1e-3, 1e5)), blast::InputError);
}

TEST_CASE("A state of an older layout is refused, not read past its end", "[gas][network][growth]") {
  ChamberNetwork net(air(), FlowMode::consistent);
  const int a = net.addChamber(vesselSpec("a", 0.002, 4e5, 500.0));
  NetworkIntegrator integrator(net, tight());
  integrator.advanceTo(1e-3);
  const std::vector<double> old(integrator.state().begin(), integrator.state().end());
  net.addConduit(conduitSpec(a, net.addChamber(vesselSpec("b", 1e-3, 1e5)), duct(1e-5)));
  CHECK_THROWS_AS(net.chamberState(a, 1e-3, old), blast::Error);
  CHECK_THROWS_AS(net.balance(1e-3, old), blast::Error);
  ChargeSpec charge;
  charge.chamber = a;
  charge.mass = 1e-3;
  charge.specificEnergy = 4e6;
  charge.time = 2e-3;
  net.addCharge(charge);
  CHECK_THROWS_AS(integrator.restart(), blast::Error);
}
