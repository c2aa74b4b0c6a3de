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
  double pressure = 0.0; // Pa, in the hole at the end
  double volume = 0.0;   // m^3
  InterfaceBalance balance;
  double solidWork = 0.0; // J, the solid's own account of the external work
  double gasEnergy = 0.0; // J, initial gas energy
};

Outcome run(Splitting splitting, int k, double solidStep) {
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
  ChamberCoupling coupling;
  coupling.chamber = hole;
  coupling.boundary = "hole";
  CoupledSimulation sim(std::move(solid), std::move(network), options, {coupling}, settings);
  const double energy0 = sim.network().balance(0.0, sim.gasState()).initialEnergy;
  sim.advanceTo(kEndTime);
  Outcome out;
  out.pressure = sim.chambers()[0].pressure;
  out.volume = sim.chambers()[0].holeVolume;
  out.balance = sim.interfaceBalance();
  out.solidWork = sim.solid().energies().externalWork;
  out.gasEnergy = energy0;
  return out;
}

double solidStep() {
  solid::SolidModel probe(mesh(), rubber());
  return 0.9 * probe.timeStep();
}

} // namespace

TEST_CASE("splitting: Lie is first order and Strang second order in the macro step",
          "[coupling][splitting]") {
  const double dt = solidStep();
  // The measure is the gas's P dV work over the run (an integral, insensitive to the phase of the
  // mesh's fastest modes that a piecewise-constant load excites). Each scheme's own k = 1 run is
  // its reference: with e(k) = C (k dt)^p, d(k) = e(k) - e(1) = C dt^p (k^p - 1), so
  // d(4) / d(2) = 2^p + 1. Macro steps beyond ~4 solid steps leave the asymptotic range here (the
  // hole's small elements ring at periods of a few solid steps).
  const auto observedOrder = [&](Splitting s) {
    const double w1 = run(s, 1, dt).balance.gasWork;
    const double d2 = run(s, 2, dt).balance.gasWork - w1;
    const double d4 = run(s, 4, dt).balance.gasWork - w1;
    INFO("d(2) = " << d2 << " J, d(4) = " << d4 << " J");
    REQUIRE(std::abs(d2) > 0.0);
    return std::log2(d4 / d2 - 1.0);
  };
  const double lie = observedOrder(Splitting::lie);
  const double strang = observedOrder(Splitting::strang);
  INFO("observed orders: Lie " << lie << ", Strang " << strang);
  // Measured 1.0 and 2.07; the margins allow the pre-asymptotic terms at k = 2..4.
  CHECK(lie == Approx(1.0).margin(0.25));
  CHECK(strang == Approx(2.0).margin(0.35));
  // And Strang's error at k = 4 is smaller than Lie's at k = 1 (against the finest Strang run).
  const double reference = run(Splitting::strang, 1, dt).balance.gasWork;
  CHECK(std::abs(run(Splitting::strang, 4, dt).balance.gasWork - reference) <
        std::abs(run(Splitting::lie, 1, dt).balance.gasWork - reference));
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
    // The solid's trapezoidal load work and p dV of the enclosure agree to the time step's order.
    CHECK(o.solidWork == Approx(o.balance.loadWork).epsilon(1e-2));
  }
}
