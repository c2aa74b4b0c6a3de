// Explosive charges that occupy volume: the explosion state, the gas volume left by the
// undetonated explosive, a column of cells in a rigid hole against the closed form of each stage.
#include "blast/core/Error.h"
#include "blast/gas/ChamberNetwork.h"
#include "blast/gas/DensityPowerEos.h"
#include "blast/gas/IdealGas.h"
#include "blast/gas/NetworkIntegrator.h"
#include "blast/gas/NobleAbelEos.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

using namespace blast::gas;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// Table 4 of the paper: nitroglycerin, Eq. (13) with gamma 1.15, a 10.99e-10, b 4; R = 264 J/(kg K)
// as for Examples 1-2.
constexpr double kGamma = 1.15, kR = 264.0, kA = 10.99e-10, kB = 4.0;
constexpr double kRhoExp = 1600.0, kPExp = 1.0e10, kTExp = 3300.0;
constexpr double kMass = 8.416, kLength = 0.526, kVod = 7580.0;
constexpr int kCells = 400;
constexpr double kAirPressure = 101325.0, kAirTemperature = 300.0;

std::shared_ptr<const EquationOfState> nitroglycerin() {
  return std::make_shared<DensityPowerEos>(kGamma, kR, kA, kB);
}

double pressureOf(double rho, double specificEnergy) {
  const double temperature = specificEnergy * (kGamma - 1.0) / kR; // u = Cv T
  return (rho + kA * std::pow(rho, kB)) * kR * temperature;        // Eq. (13)
}

int chamber(ChamberNetwork &net, const std::string &name, double volume,
            VolumeLaw law = VolumeLaw::constant) {
  ChamberSpec spec;
  spec.name = name;
  spec.volume = volume;
  spec.pressure = kAirPressure;
  spec.temperature = kAirTemperature;
  return net.addChamber(spec, law);
}

ChargeSpec column(int hole) {
  ChargeSpec charge;
  charge.name = "ng";
  charge.chamber = hole;
  charge.mass = kMass;
  charge.density = kRhoExp;
  charge.pressure = kPExp;
  charge.cells = kCells;
  charge.columnLength = kLength;
  charge.detonationVelocity = kVod;
  return charge;
}

IntegratorOptions tight() {
  IntegratorOptions o;
  o.relativeTolerance = 1e-10;
  o.absoluteTolerance = 1e-12;
  return o;
}

// Midway between the detonations of cells k-1 and k (k cells detonated), k = 1..N.
double afterCells(int k) {
  return (k + 0.5) * kLength / (kCells * kVod);
}
} // namespace

TEST_CASE("The explosion state is stated by energy, temperature or pressure at the explosive's density",
          "[gas][detonation][charge]") {
  const auto eos = nitroglycerin();
  const double cv = kR / (kGamma - 1.0);
  ChargeSpec charge;
  charge.mass = 1.0;
  charge.density = kRhoExp;
  charge.specificEnergy = 5.0e6;
  // Tolerances: closed forms of Eq. (13) with u = Cv T; only round-off separates them.
  CHECK(explosionSpecificEnergy(charge, *eos) == 5.0e6);
  charge.specificEnergy = 0.0;
  charge.temperature = kTExp;
  CHECK_THAT(explosionSpecificEnergy(charge, *eos), WithinRel(cv * kTExp, 1e-14));
  charge.temperature = 0.0;
  charge.pressure = kPExp;
  const double tOfP = kPExp / ((kRhoExp + kA * std::pow(kRhoExp, kB)) * kR);
  CHECK_THAT(explosionSpecificEnergy(charge, *eos), WithinRel(cv * tOfP, 1e-13));
  // Noble-Abel has no state at or beyond 1/covolume (here 1000 kg/m^3): an input error, not a NaN.
  const NobleAbelEos covolume(kGamma, kR, 1e-3);
  CHECK_THROWS_AS(explosionSpecificEnergy(charge, covolume), blast::InputError);
}

TEST_CASE("Table 4's explosion state is inconsistent with Eq. (13) at R = 264 J/(kg K)",
          "[gas][detonation][charge]") {
  // The numbers quoted in models/example3-borehole.yaml and the README, to their printed digits.
  const double compressibility = kRhoExp + kA * std::pow(kRhoExp, kB);  // kg/m^3
  CHECK_THAT(kPExp / (compressibility * kTExp), WithinAbs(344.0, 0.5)); // the R Table 4 needs
  const auto eos = nitroglycerin();
  CHECK_THAT(eos->pressure(kRhoExp, kTExp), WithinRel(7.67e9, 1e-3)); // P at 1600 kg/m^3 and 3300 K
  // The density at 10 GPa and 3300 K: the initial state of a chamber at that pressure.
  ChamberNetwork net(eos, FlowMode::consistent);
  ChamberSpec spec;
  spec.name = "probe";
  spec.volume = 1.0;
  spec.pressure = kPExp;
  spec.temperature = kTExp;
  net.addChamber(spec);
  CHECK_THAT(net.initialState()[0], WithinRel(1726.0, 1e-3));
  // Stated by pressure, the model's T_exp is P / ((rho + a rho^b) R) = 4300 K instead of 3300 K.
  CHECK_THAT(explosionTemperature(*eos, kRhoExp, kPExp), WithinRel(4303.0, 1e-3));
}

TEST_CASE("A column of explosion cells in a rigid hole follows the closed form of each stage",
          "[gas][network][detonation][charge]") {
  // The hole is the column's volume and a clearance of 1e-6 of it (air): without a gap the first
  // cell's products stay at the explosion state instead of mixing into the whole hole.
  const double cellMass = kMass / kCells;
  const double columnVolume = kMass / kRhoExp;
  const double holeVolume = columnVolume * (1.0 + 1e-6);
  for (const double gap : {0.0, holeVolume}) { // without and with a gap as long as the column
    INFO("gap " << gap << " m^3");
    ChamberNetwork net(nitroglycerin(), FlowMode::consistent);
    const int hole = chamber(net, "hole", holeVolume + gap);
    net.addCharge(column(hole));
    const auto y0 = net.initialState();
    const double airMass = y0[0];
    const double airEnergy = y0[1];
    // The air fills what the explosive leaves, at the chamber's initial state.
    // Tolerance: the EOS root for the initial density is solved to ~1e-15.
    CHECK_THAT(pressureOf(airMass / (holeVolume + gap - columnVolume), airEnergy / airMass),
               WithinRel(kAirPressure, 1e-12));
    const double uExp = explosionSpecificEnergy(column(hole), net.eos());
    NetworkIntegrator integrator(net, tight());
    for (const int k : {1, 2, 100, 399, 400}) {
      INFO(k << " cells");
      const double t = afterCells(k);
      integrator.advanceTo(t);
      const ChamberState s = net.chamberState(hole, t, integrator.state());
      const double mass = airMass + k * cellMass;
      const double volume = holeVolume + gap - (kCells - k) * cellMass / kRhoExp;
      const double energy = airEnergy + k * cellMass * uExp;
      // Tolerances: no flow and no wall motion, so between detonations the state is the sum of
      // the cells' sources: round-off only (400 additions).
      CHECK_THAT(s.volume, WithinRel(volume, 1e-12));
      CHECK_THAT(s.mass, WithinRel(mass, 1e-12));
      CHECK_THAT(s.energy, WithinRel(energy, 1e-12));
      CHECK_THAT(s.pressure, WithinRel(pressureOf(mass / volume, energy / mass), 1e-11));
      CHECK_THAT(net.chargeVolume(hole), WithinAbs((kCells - k) * cellMass / kRhoExp, 1e-15));
      if (gap == 0.0) {
        // Every stage is at the explosion state: the clearance's air changes the density by
        // (clearance) / (k cells' volume) <= 4e-4 and the pressure by ~4x that (Eq. 13's rho^4).
        CHECK_THAT(s.pressure, WithinRel(kPExp, 2e-3));
      }
    }
    if (gap > 0.0) {
      // All the products mixed into the gap: the hole at twice the explosive's volume.
      const ChamberState s = net.chamberState(hole, integrator.time(), integrator.state());
      CHECK(s.pressure < 0.2 * kPExp);
    }
    const NetworkBalance b = net.balance(integrator.time(), integrator.state());
    CHECK_THAT(b.detonatedMass, WithinRel(kMass, 1e-12));
    CHECK(b.massError() < 1e-14);
    CHECK(b.energyError() < 1e-14);
    CHECK(b.work == 0.0); // releasing the explosive's volume moves no wall
  }
}

TEST_CASE("A gap beyond the column fills when the front reaches the column's end",
          "[gas][network][detonation][charge]") {
  // Example 3's layout: the column, and the rest of the hole joined to it by the hole's section,
  // closed by the undetonated explosive until the last cell.
  const double columnVolume = kMass / kRhoExp;
  ChamberNetwork net(nitroglycerin(), FlowMode::consistent);
  const int hole = chamber(net, "column", columnVolume * (1.0 + 1e-6));
  const int gap = chamber(net, "gap", 0.01 - columnVolume);
  ConduitSpec top;
  top.name = "column_top";
  top.from = hole;
  top.to = gap;
  top.geometry.inletArea = 0.01;
  top.geometry.outletArea = 0.01;
  top.geometry.length = 0.474;
  top.geometry.hydraulicDiameter = 0.02;
  top.opensOn = "ng_detonated";
  net.addConduit(top);
  net.addCharge(column(hole));
  NetworkIntegrator integrator(net, tight());
  const auto y0 = net.initialState();
  integrator.advanceTo(afterCells(399));
  // The gap is still closed: its air untouched to the last bit.
  CHECK(integrator.state()[2] == y0[2]);
  const double end = net.detonations().back().time; // L / VOD
  integrator.advanceTo(end);
  const double peak = net.chamberState(hole, end, integrator.state()).pressure;
  CHECK_THAT(peak, WithinRel(kPExp, 2e-3)); // all 400 cells at the explosion state
  integrator.advanceTo(end + 1e-3);
  const auto y = integrator.state();
  const ChamberState c = net.chamberState(hole, end + 1e-3, y);
  const ChamberState g = net.chamberState(gap, end + 1e-3, y);
  // The products filled the gap: the pressure dropped (paper Fig. 22) towards that of the
  // products spread over the whole hole (1.2 GPa if well mixed), and the two ends equalised.
  CHECK(c.pressure < 0.3 * peak);
  CHECK(g.mass > 100.0 * y0[2]);
  // 1e-3: the pressures settle through a choked then subsonic outflow within ~0.2 ms; 1 ms later
  // they agree to better than this (measured 2e-16 in models/example3-borehole.yaml).
  CHECK_THAT(c.pressure, WithinRel(g.pressure, 1e-3));
  const NetworkBalance b = net.balance(integrator.time(), y);
  // Tolerances: the accumulators are integrated with the chambers; round-off.
  CHECK(b.massError() < 1e-13);
  CHECK(b.energyError() < 1e-13);
}

TEST_CASE("The gas volume is the chamber's minus the undetonated explosive for every volume law",
          "[gas][network][detonation][charge]") {
  // An ideal gas and two cells: the first at 1 ms, the second at 2 ms. Each law's chamber has
  // 1e-3 m^3 at t = 0 and the explosive 4e-4 m^3.
  const auto gas = std::make_shared<IdealGas>(1.25, 300.0);
  const double volume0 = 1e-3, explosive = 4e-4, mass = 0.4, energy = 4e6;
  ChargeSpec charge;
  charge.mass = mass;
  charge.density = mass / explosive;
  charge.specificEnergy = energy;
  charge.cells = 2;
  charge.time = 0.0;
  charge.columnLength = 2e-3 * 1000.0; // L / VOD = 2 ms: cells at 1 and 2 ms
  charge.detonationVelocity = 1000.0;

  SECTION("table: the released volume does no work; the later expansion is isentropic") {
    ChamberNetwork net(gas, FlowMode::consistent);
    ChamberSpec spec;
    spec.name = "v";
    spec.volume = volume0;
    spec.pressure = 1e5;
    spec.volumeTableTime = {0.0, 3e-3, 4e-3};
    spec.volumeTableValue = {volume0, volume0, 2.0 * volume0};
    const int v = net.addChamber(spec, VolumeLaw::table);
    charge.chamber = v;
    net.addCharge(charge);
    NetworkIntegrator integrator(net, tight());
    integrator.advanceTo(1.5e-3);
    CHECK_THAT(net.chamberState(v, 1.5e-3, integrator.state()).volume,
               WithinRel(volume0 - 0.5 * explosive, 1e-14));
    integrator.advanceTo(3e-3);
    const ChamberState before = net.chamberState(v, 3e-3, integrator.state());
    CHECK_THAT(before.volume, WithinRel(volume0, 1e-14));
    CHECK(net.balance(3e-3, integrator.state()).work == 0.0);
    integrator.advanceTo(5e-3);
    const ChamberState after = net.chamberState(v, 5e-3, integrator.state());
    // Ideal gas, adiabatic: U V^(gamma-1) constant from the whole chamber's volume on.
    // Tolerance: rtol 1e-10 over the ramp.
    CHECK_THAT(after.energy, WithinRel(before.energy * std::pow(0.5, 0.25), 1e-8));
    const NetworkBalance b = net.balance(5e-3, integrator.state());
    CHECK_THAT(b.work, WithinRel(before.energy - after.energy, 1e-8));
    CHECK(b.energyError() < 1e-13);
  }

  SECTION("body: the gas behind the projectile starts at the chamber's volume minus the explosive") {
    ChamberNetwork net(gas, FlowMode::consistent);
    const int v = chamber(net, "gun", volume0);
    BodySpec body;
    body.name = "shot";
    body.chamber = v;
    body.mass = 1.0;
    body.boreArea = 1e-3;
    body.travel = 10.0;
    body.backPressure = 0.0;
    net.addBody(body);
    charge.chamber = v;
    net.addCharge(charge);
    NetworkIntegrator integrator(net, tight());
    // Before the first cell: 1 atm on both faces would leave the shot at rest; with no back
    // pressure it moves a little, and the gas volume is still 6e-4 m^3 plus the bore's travel.
    integrator.advanceTo(0.9e-3);
    const auto y = integrator.state();
    const double travel = y[static_cast<std::size_t>(net.bodySlot(0))];
    CHECK_THAT(net.chamberState(v, 0.9e-3, y).volume, WithinRel(volume0 - explosive + 1e-3 * travel, 1e-13));
    integrator.advanceTo(2.5e-3);
    const auto z = integrator.state();
    const double travel2 = z[static_cast<std::size_t>(net.bodySlot(0))];
    CHECK_THAT(net.chamberState(v, 2.5e-3, z).volume, WithinRel(volume0 + 1e-3 * travel2, 1e-13));
    const NetworkBalance b = net.balance(2.5e-3, z);
    // The work on the shot is its kinetic energy (no friction, no back pressure). The work is a
    // linear accumulator, the kinetic energy quadratic in the velocity: they differ by the
    // integrator's global error (rtol 1e-10 a step, the pressure jumping four decades at each
    // cell; measured 5e-6), so 2e-5.
    CHECK_THAT(b.work, WithinRel(net.bodyKineticEnergy(0, z), 2e-5));
    CHECK(b.energyError() < 1e-13);
  }

  SECTION("external: the solid's volume minus the explosive; the gas sees the solid's rate") {
    ChamberNetwork net(gas, FlowMode::consistent);
    const int v = chamber(net, "borehole", volume0, VolumeLaw::external);
    charge.chamber = v;
    net.addCharge(charge);
    NetworkIntegrator integrator(net, tight());
    integrator.advanceTo(1.5e-3);
    CHECK_THAT(net.chamberState(v, 1.5e-3, integrator.state()).volume,
               WithinRel(volume0 - 0.5 * explosive, 1e-14));
    // The solid reports a larger volume growing at 0.1 m^3/s: the gas volume follows it less the
    // explosive still there, and the P dV work uses the solid's rate only.
    net.setExternalVolume(v, 1.5e-3, 1.2 * volume0, 0.1);
    integrator.restart();
    const ChamberState s = net.chamberState(v, 1.5e-3, integrator.state());
    CHECK_THAT(s.volume, WithinRel(1.2 * volume0 - 0.5 * explosive, 1e-14));
    CHECK(s.volumeRate == 0.1);
    std::vector<double> ydot(integrator.state().size());
    net.explicitRhs(1.5e-3, integrator.state(), ydot);
    CHECK_THAT(ydot[1], WithinRel(-s.pressure * 0.1, 1e-14));
    CHECK_THAT(ydot.back(), WithinRel(s.pressure * 0.1, 1e-14));
  }
}

TEST_CASE("Charges that do not fit or state no valid explosion state are refused",
          "[gas][detonation][charge]") {
  ChamberNetwork net(nitroglycerin(), FlowMode::consistent);
  const int hole = chamber(net, "hole", 1e-3);
  ChargeSpec charge;
  charge.chamber = hole;
  charge.mass = 1.6;
  charge.density = kRhoExp; // 1e-3 m^3: no room left for any gas
  charge.temperature = kTExp;
  CHECK_THROWS_WITH(net.addCharge(charge), Catch::Contains("does not fit") && Catch::Contains("> 1600"));
  charge.density = 0.0;
  charge.temperature = 0.0;
  charge.pressure = kPExp;
  CHECK_THROWS_WITH(net.addCharge(charge), Catch::Contains("needs its density"));
  charge.temperature = kTExp;
  CHECK_THROWS_WITH(net.addCharge(charge), Catch::Contains("exactly one of"));
  CHECK(net.detonations().empty());
}
