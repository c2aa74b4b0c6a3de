// Operator splitting of a gas-filled hole in a soft elastic block that vents through an orifice:
// Lie is first order and Strang second order in the macro step (the solid's own step held fixed,
// so only the splitting error changes), against the finest coupling; and the work across the
// interface balances.
#include "blast/coupling/CoupledSimulation.h"
#include "blast/gas/IdealGas.h"
#include "blast/solid/MeshGenerator.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace blast;
using namespace blast::coupling;

namespace {

constexpr double kEndTime = 1.5e-3; // s: about two wave transits of the block

const solid::Mesh &mesh() {
  static const solid::Mesh m = [] {
    solid::BlockGeometry g;
    g.width = 0.3;
    g.height = 0.3;
    g.size = 0.03;
    g.refinementDistance = 0.08;
    g.holes.push_back({"hole", 0.15, 0.15, 0.03, 0.006});
    return solid::MeshGenerator::block(g);
  }();
  return m;
}

solid::SolidSettings rubber() {
  solid::SolidSettings s;
  s.material = {1000.0, 1.0e8, 0.3}; // soft, so that the hole breathes by a few per cent
  return s;
}

struct Outcome {
  double pressure = 0.0;  // Pa, in the hole at the end
  double volume = 0.0;    // m^3, enclosed by the hole's boundary
  double gasVolume = 0.0; // m^3, the gas's
  double volume0 = 0.0;   // m^3, the hole's at the start
  InterfaceBalance balance;
  double solidWork = 0.0; // J, the solid's own account of the external work
  double gasEnergy = 0.0; // J, initial gas energy
  long macroSteps = 0;
};

// maxK > k: the macro step adapts between k and maxK to keep the pressure change per step near `change`.
Outcome run(Splitting splitting, int k, double solidStep, DetonationFront front = {}, int maxK = 0,
            double change = 0.01) {
  auto network = std::make_unique<gas::ChamberNetwork>(std::make_shared<gas::IdealGas>(1.4, 287.0),
                                                       gas::FlowMode::consistent);
  gas::ChamberSpec holeSpec;
  holeSpec.name = "hole";
  holeSpec.pressure = 1.0e6;
  const int hole = network->addChamber(holeSpec, gas::VolumeLaw::external);
  gas::ChamberSpec outsideSpec;
  outsideSpec.name = "outside";
  outsideSpec.reservoir = true;
  const int outside = network->addChamber(outsideSpec);
  gas::ConduitSpec orifice;
  orifice.name = "orifice";
  orifice.from = hole;
  orifice.to = outside;
  orifice.geometry = {2e-3, 2e-3, 0.01, gas::circularHydraulicDiameter(2e-3), 0.0};
  network->addConduit(orifice);
  auto solid = std::make_unique<solid::SolidModel>(mesh(), rubber());
  solid->setTimeStep(solidStep);
  gas::IntegratorOptions options;
  options.relativeTolerance = 1e-11; // far below the splitting errors measured here
  options.absoluteTolerance = 1e-13;
  CouplingSettings settings;
  settings.splitting = splitting;
  settings.solidStepsPerMacroStep = k;
  settings.maxSolidStepsPerMacroStep = maxK;
  settings.macroStepPressureChange = change;
  ChamberCoupling coupling;
  coupling.chamber = hole;
  coupling.boundary = "hole";
  coupling.front = front;
  CoupledSimulation sim(std::move(solid), std::move(network), options, {coupling}, settings);
  const double energy0 = sim.network().balance(0.0, sim.gasState()).initialEnergy;
  const double volume0 = sim.chambers()[0].holeVolume;
  sim.advanceTo(kEndTime);
  Outcome out;
  out.pressure = sim.chambers()[0].pressure;
  out.volume = sim.chambers()[0].holeVolume;
  out.volume0 = volume0;
  out.gasVolume = sim.network().chamberStates(sim.time(), sim.gasState())[0].volume;
  out.balance = sim.interfaceBalance();
  out.solidWork = sim.solid().energies().externalWork;
  out.gasEnergy = energy0;
  out.macroSteps = sim.macroSteps();
  return out;
}

double solidStep() {
  solid::SolidModel probe(mesh(), rubber());
  return 0.9 * probe.timeStep();
}

} // namespace

TEST_CASE("splitting: Lie is first order and Strang second order in the macro step",
          "[coupling][splitting]") {
  // A solid step of a quarter of the usual keeps macro steps of 2-8 solid steps in the asymptotic
  // range (longer ones ring the hole's small elements at periods of a few usual steps).
  const double dt = 0.25 * solidStep();
  // The measure is the hole's pressure at the end. Each scheme's own k = 1 run is its reference:
  // with e(k) = C (k dt)^p, d(k) = e(k) - e(1) = C dt^p (k^p - 1), so d(4) / d(2) = 2^p + 1 and
  // d(8) / d(4) = (8^p - 1) / (4^p - 1).
  struct Orders {
    double coarse = 0.0, fine = 0.0;
  };
  const auto observedOrders = [&](Splitting s) {
    const double p1 = run(s, 1, dt).pressure;
    const double d2 = run(s, 2, dt).pressure - p1;
    const double d4 = run(s, 4, dt).pressure - p1;
    const double d8 = run(s, 8, dt).pressure - p1;
    INFO("d(2) = " << d2 << " Pa, d(4) = " << d4 << " Pa, d(8) = " << d8 << " Pa");
    REQUIRE(std::abs(d2) > 0.0);
    Orders o;
    o.fine = std::log2(d4 / d2 - 1.0);
    // (8^p - 1) / (4^p - 1) = 2^p + 1 / (2^p + 1): solve for 2^p by bisection on p in [0, 4].
    const double ratio = d8 / d4;
    double lo = 0.0, hi = 4.0;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      const double q = std::pow(2.0, mid);
      ((q * q * q - 1.0) / (q * q - 1.0) < ratio ? lo : hi) = mid;
    }
    o.coarse = 0.5 * (lo + hi);
    return o;
  };
  const Orders lie = observedOrders(Splitting::lie);
  const Orders strang = observedOrders(Splitting::strang);
  INFO("observed orders (k = 2-4, 4-8): Lie " << lie.fine << ", " << lie.coarse << "; Strang " << strang.fine
                                              << ", " << strang.coarse);
  // Measured 0.94, 0.91 and 1.99, 1.86; the margins allow the pre-asymptotic terms.
  CHECK(lie.fine == Approx(1.0).margin(0.2));
  CHECK(lie.coarse == Approx(1.0).margin(0.2));
  CHECK(strang.fine == Approx(2.0).margin(0.2));
  CHECK(strang.coarse == Approx(2.0).margin(0.2));
  // And Strang's error at k = 4 is smaller than Lie's at k = 1 (against the finest Strang run).
  const double reference = run(Splitting::strang, 1, dt).pressure;
  CHECK(std::abs(run(Splitting::strang, 4, dt).pressure - reference) <
        std::abs(run(Splitting::lie, 1, dt).pressure - reference));
}

TEST_CASE("splitting: the gas's P dV work is the work of its pressure on the solid", "[coupling][energy]") {
  const double dt = solidStep();
  for (auto s : {Splitting::lie, Splitting::strang}) {
    const Outcome o = run(s, 4, dt);
    INFO((s == Splitting::lie ? "lie" : "strang")
         << ": gas work " << o.balance.gasWork << " J, load work " << o.balance.loadWork
         << " J, solid's work " << o.solidWork);
    REQUIRE(o.balance.gasWork > 1e-3 * o.gasEnergy); // the wall moved and took work
    // Each macro step within 1e-3 of the gas energy (the coupling's promise), the run's total too.
    CHECK(o.balance.largestStepMismatch < 1e-3 * o.gasEnergy);
    CHECK(std::abs(o.balance.mismatch()) < 1e-3 * o.gasEnergy);
    // The load work is the solid's own account of it (the gas is its only load here).
    CHECK(o.solidWork == Approx(o.balance.loadWork).epsilon(1e-12));
  }
}

TEST_CASE("splitting: only the walls the gas loads change its volume (a detonation front)",
          "[coupling][energy]") {
  const double dt = solidStep();
  // A front that sweeps up the hole in 0.3 ms: until then the wall ahead of it is not loaded, and
  // its motion must not expand the gas (it would do P dV work the solid never receives).
  DetonationFront front;
  front.axis = 1;
  front.from = 0.12;
  front.to = 0.18;
  front.velocity = 200.0;
  const Outcome o = run(Splitting::strang, 1, dt, front);
  INFO("gas work " << o.balance.gasWork << " J, solid's work " << o.solidWork << " J; gas volume "
                   << o.gasVolume << " m^3, hole " << o.volume << " m^3");
  REQUIRE(o.balance.gasWork > 1e-3 * o.gasEnergy);
  CHECK(o.solidWork == Approx(o.balance.loadWork).epsilon(1e-12));
  CHECK(std::abs(o.balance.mismatch()) < 1e-3 * o.gasEnergy);
  CHECK(o.balance.largestStepMismatch < 1e-3 * o.gasEnergy);
  // The unloaded wall moved too: the gas's volume change is not the hole's (they differ by 4.6 %
  // of it here, built up while the front runs).
  CHECK(std::abs(o.gasVolume - o.volume) > 0.02 * std::abs(o.volume - o.volume0));
}

TEST_CASE("splitting: an adaptive macro step grows while the pressure changes slowly",
          "[coupling][splitting]") {
  const double dt = 0.25 * solidStep(); // as in the order test: k up to 8 stays asymptotic
  const Outcome fine = run(Splitting::strang, 1, dt);
  const Outcome fixed = run(Splitting::strang, 8, dt);
  // 1e-2 of the pressure per macro step: the hole vents by a quarter over the run and breathes by a
  // few per cent, so k grows towards 8 and falls back while the wall rings.
  const Outcome adaptive = run(Splitting::strang, 1, dt, {}, 8, 1e-2);
  INFO("macro steps: fine " << fine.macroSteps << ", adaptive " << adaptive.macroSteps << ", k = 8 "
                            << fixed.macroSteps << "; end pressures " << fine.pressure << ", "
                            << adaptive.pressure << ", " << fixed.pressure << " Pa");
  CHECK(adaptive.macroSteps < fine.macroSteps / 2);
  // Its splitting error is at most that of the largest k it may take.
  CHECK(std::abs(adaptive.pressure - fine.pressure) <= std::abs(fixed.pressure - fine.pressure));
  CHECK(std::abs(adaptive.balance.mismatch()) < 1e-3 * adaptive.gasEnergy);
}
