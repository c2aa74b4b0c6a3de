// The chamber network and its integrator against closed forms and conservation laws.
#include "JacobianCheck.h"
#include "blast/gas/ChamberNetwork.h"
#include "blast/gas/ConduitSolver.h"
#include "blast/gas/DensityPowerEos.h"
#include "blast/gas/IdealGas.h"
#include "blast/gas/NetworkIntegrator.h"
#include "blast/gas/NobleAbelEos.h"
#include "blast/gas/RealGasConduit.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <span>
#include <utility>
#include <vector>

using namespace blast::gas;
using Catch::Matchers::WithinRel;

namespace {
std::shared_ptr<const EquationOfState> air() {
  return std::make_shared<IdealGas>(1.4, 287.0);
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

int vessel(ChamberNetwork &net, const std::string &name, double volume, double pressure,
           double temperature = 300.0) {
  ChamberSpec spec;
  spec.name = name;
  spec.volume = volume;
  spec.pressure = pressure;
  spec.temperature = temperature;
  return net.addChamber(spec);
}

int reservoir(ChamberNetwork &net, double pressure) {
  ChamberSpec spec;
  spec.name = "outside";
  spec.reservoir = true;
  spec.pressure = pressure;
  spec.temperature = 300.0;
  return net.addChamber(spec);
}

int connect(ChamberNetwork &net, int from, int to, const ConduitGeometry &g,
            const std::string &opensOn = "") {
  ConduitSpec spec;
  spec.name = std::string("c").append(std::to_string(net.conduitCount()));
  spec.from = from;
  spec.to = to;
  spec.geometry = g;
  spec.opensOn = opensOn;
  return net.addConduit(spec);
}

IntegratorOptions tight() {
  IntegratorOptions o;
  o.relativeTolerance = 1e-10;
  o.absoluteTolerance = 1e-12;
  return o;
}
} // namespace

TEST_CASE("Choked blowdown of a vessel follows the isentropic closed form", "[gas][network][closed-form]") {
  ChamberNetwork net(air(), FlowMode::consistent);
  const double volume = 0.01, area = 1e-4, p0 = 1e6, t0 = 300.0, gamma = 1.4, r = 287.0;
  const int v = vessel(net, "vessel", volume, p0, t0);
  connect(net, v, reservoir(net, 100.0), duct(area));
  NetworkIntegrator integrator(net, tight());
  const double phiStar = std::pow(2.0 / (gamma + 1.0), (gamma + 1.0) / (2.0 * (gamma - 1.0)));
  const double tau = volume / (area * std::sqrt(gamma * r * t0) * phiStar);
  for (const double t : {0.1, 0.3, 0.6}) {
    integrator.advanceTo(t);
    const double x = 1.0 + 0.5 * (gamma - 1.0) * t / tau;
    // Tolerance: integrator rtol 1e-10; the choked plateau of the conduit table is exact.
    CHECK_THAT(net.chamberState(v, t, integrator.state()).pressure,
               WithinRel(p0 * std::pow(x, -2.0 * gamma / (gamma - 1.0)), 1e-7));
  }
  const NetworkBalance b = net.balance(integrator.time(), integrator.state());
  CHECK(b.massError() < 1e-13);
  CHECK(b.energyError() < 1e-13);
}

TEST_CASE("Two closed vessels equalise pressure and conserve mass and energy",
          "[gas][network][conservation]") {
  ChamberNetwork net(air(), FlowMode::consistent);
  const int a = vessel(net, "a", 0.002, 5e5, 400.0);
  const int b = vessel(net, "b", 0.001, 1e5, 300.0);
  connect(net, a, b, duct(2e-5, 0.05, 0.02));
  NetworkIntegrator integrator(net, tight());
  const auto y0 = net.initialState();
  integrator.advanceTo(5.0);
  const auto y = integrator.state();
  const ChamberState sa = net.chamberState(a, 5.0, y);
  const ChamberState sb = net.chamberState(b, 5.0, y);
  // Equalised: the pressure difference decays exponentially near equilibrium (time constant ~0.1 s).
  CHECK_THAT(sa.pressure, WithinRel(sb.pressure, 1e-6));
  // A closed system: total mass and energy are linear invariants, kept to round-off.
  CHECK_THAT(y[0] + y[2], WithinRel(y0[0] + y0[2], 1e-13));
  CHECK_THAT(y[1] + y[3], WithinRel(y0[1] + y0[3], 1e-13));
  // The final pressure of adiabatic ideal-gas vessels joined together: U_total = P (Va + Vb) / (gamma-1).
  const double uTotal = y0[1] + y0[3];
  CHECK_THAT(sa.pressure, WithinRel(0.4 * uTotal / 0.003, 1e-6));
}

namespace {
// Three vessels through short wide ducts: stiff (the small vessel's time constant ~1e-6 s) and
// nonlinear (choked, then subsonic) over the 0.05 s taken.
std::pair<IntegratorStatistics, double> stiffChain(int iterations, NewtonPredictor predictor) {
  ChamberNetwork net(air(), FlowMode::consistent);
  const int a = vessel(net, "a", 1e-3, 5e6, 400.0);
  const int b = vessel(net, "b", 1e-5, 1e5, 300.0);
  const int c = vessel(net, "c", 1e-4, 1e5, 300.0);
  connect(net, a, b, duct(1e-4, 0.01));
  connect(net, b, c, duct(1e-4, 0.01));
  IntegratorOptions options;
  options.relativeTolerance = 1e-6;
  options.absoluteTolerance = 1e-8;
  options.maxNewtonIterations = iterations;
  options.predictor = predictor;
  NetworkIntegrator integrator(net, options);
  integrator.advanceTo(0.05);
  return {integrator.statistics(), net.chamberState(c, 0.05, integrator.state()).pressure};
}
} // namespace

TEST_CASE("The Newton iterations allowed per stage reach ARKODE and change only the cost",
          "[gas][network][solver]") {
  // Two iterations a stage often fail where five converge (one alone lets the step collapse); each
  // failure cuts the step.
  const auto [two, pressureTwo] = stiffChain(2, NewtonPredictor::previousSolution);
  const auto [five, pressureFive] = stiffChain(5, NewtonPredictor::previousSolution);
  CHECK(two.steps > 2 * five.steps); // 316 against 79 when measured
  // The same solution to the tolerances (rtol 1e-6 over a few hundred steps).
  CHECK_THAT(pressureTwo, WithinRel(pressureFive, 1e-4));
}

TEST_CASE("The Newton predictor reaches ARKODE and changes only the cost", "[gas][network][solver]") {
  const auto [previous, pressurePrevious] = stiffChain(3, NewtonPredictor::previousSolution);
  const auto [extrapolated, pressureExtrapolated] = stiffChain(3, NewtonPredictor::extrapolated);
  // Extrapolated stages start nearer the solution: 2485 Newton iterations against 3007 measured.
  CHECK(extrapolated.newtonIterations < previous.newtonIterations);
  CHECK_THAT(pressureExtrapolated, WithinRel(pressurePrevious, 1e-4));
}

TEST_CASE("Flow reverses when the downstream chamber has the higher pressure", "[gas][network][reversal]") {
  ChamberNetwork net(air(), FlowMode::consistent);
  const int a = vessel(net, "a", 0.001, 1e5);
  const int b = vessel(net, "b", 0.001, 3e5);
  const int k = connect(net, a, b, duct(1e-5));
  const auto y = net.initialState();
  const ConduitFlow flow = net.conduitFlow(k, 0.0, y);
  CHECK(flow.massFlow < 0.0);
  CHECK(flow.choked); // 1/3 is below the critical ratio 0.528 for gamma = 1.4
  std::vector<double> ydot(y.size());
  net.implicitRhs(0.0, y, ydot);
  CHECK(ydot[0] > 0.0);
  CHECK(ydot[2] < 0.0);
  CHECK(ydot[0] == -ydot[2]);
}

TEST_CASE("A closed conduit carries nothing and a zero-area one is never NaN", "[gas][network][closed]") {
  ChamberNetwork net(air(), FlowMode::consistent);
  const int a = vessel(net, "a", 0.001, 5e5);
  const int k = connect(net, a, reservoir(net, 1e5), duct(0.0));
  const auto y = net.initialState();
  const ConduitFlow flow = net.conduitFlow(k, 0.0, y);
  CHECK(flow.massFlow == 0.0);
  CHECK(std::isfinite(flow.machIn));
}

using blast::gas::testing::checkJacobian;

TEST_CASE("The analytic Jacobian matches finite differences of the implicit right-hand side",
          "[gas][network][jacobian]") {
  ChamberNetwork net(air(), FlowMode::consistent);
  const int a = vessel(net, "a", 0.002, 4e5, 500.0);
  const int b = vessel(net, "b", 0.001, 3.8e5, 300.0); // subsonic between a and b
  const int c = vessel(net, "c", 0.001, 1e5, 300.0);
  connect(net, a, b, duct(1e-5, 0.05, 0.03));
  connect(net, b, c, duct(2e-5));                     // choked
  connect(net, c, reservoir(net, 1.2e5), duct(1e-5)); // reversed, subsonic
  const auto y = net.initialState();
  CHECK_FALSE(net.conduitFlow(0, 0.0, y).choked);
  CHECK(net.conduitFlow(1, 0.0, y).choked);
  CHECK(net.conduitFlow(2, 0.0, y).massFlow < 0.0);
  checkJacobian(net, y, 1e-4);
}

TEST_CASE("A projectile driven by an isentropic expansion gets the isentropic work", "[gas][network][body]") {
  ChamberNetwork net(air(), FlowMode::consistent);
  const double v0 = 1e-3, area = 1e-3, travel = 1.0, p0 = 1e7, t0 = 1000.0, gamma = 1.4;
  const int gun = vessel(net, "gun", v0, p0, t0);
  BodySpec body;
  body.name = "shot";
  body.chamber = gun;
  body.mass = 1.0;
  body.boreArea = area;
  body.travel = travel;
  net.addBody(body);
  const int out = reservoir(net, 1e5);
  connect(net, gun, out, duct(area), "shot_exit");
  NetworkIntegrator integrator(net, tight());
  const double u0 = net.initialState()[1];
  integrator.advanceTo(0.5);
  REQUIRE(integrator.events().size() == 1);
  CHECK(integrator.events()[0].name == "shot_exit");
  CHECK(net.bodyHasExited(0));
  // Ideal gas, no back pressure: W = U0 [1 - (V0/V1)^(gamma-1)], all of it kinetic energy.
  const double work = u0 * (1.0 - std::pow(v0 / (v0 + area * travel), gamma - 1.0));
  // Tolerance: rtol 1e-10 over the expansion plus the root location (round-off).
  CHECK_THAT(net.bodyKineticEnergy(0, integrator.state()), WithinRel(work, 1e-6));
  const NetworkBalance b = net.balance(integrator.time(), integrator.state());
  CHECK(b.ventedMass > 0.9 * b.initialMass); // the gun vented once the shot left
  CHECK(b.energyError() < 1e-12);
}

TEST_CASE("A column of explosion cells detonates in turn at the velocity of detonation",
          "[gas][network][detonation]") {
  ChamberNetwork net(air(), FlowMode::consistent);
  const int hole = vessel(net, "hole", 1e-3, 1e5);
  ChargeSpec charge;
  charge.chamber = hole;
  charge.mass = 0.4;
  charge.specificEnergy = 4e6;
  charge.cells = 400;
  charge.columnLength = 0.526;
  charge.detonationVelocity = 7580.0;
  net.addCharge(charge);
  REQUIRE(net.detonations().size() == 400);
  // The column is consumed at L / VOD = 69.39 us.
  CHECK_THAT(net.detonations().back().time, WithinRel(0.526 / 7580.0, 1e-14));
  NetworkIntegrator integrator(net, tight());
  integrator.advanceTo(0.50125 * 0.526 / 7580.0); // between cells 200 and 201
  const NetworkBalance half = net.balance(integrator.time(), integrator.state());
  CHECK_THAT(half.detonatedMass, WithinRel(0.2, 1e-12)); // exactly 200 of 400 cells
  integrator.advanceTo(1e-4);
  const NetworkBalance all = net.balance(integrator.time(), integrator.state());
  CHECK_THAT(all.detonatedMass, WithinRel(0.4, 1e-12));
  CHECK_THAT(all.detonatedEnergy, WithinRel(0.4 * 4e6, 1e-12));
  CHECK(all.massError() < 1e-13);
  CHECK(all.energyError() < 1e-13);
}

namespace {
// Eq. (13) with Example 3's nitroglycerin constants (R = 344 J/(kg K): 10 GPa at 1600 kg/m^3, 3300 K).
std::shared_ptr<const EquationOfState> nitroglycerin() {
  return std::make_shared<DensityPowerEos>(1.15, 344.0, 10.99e-10, 4.0);
}
int hotReservoir(ChamberNetwork &net, double pressure, double temperature) {
  ChamberSpec spec;
  spec.name = "hot-outside";
  spec.reservoir = true;
  spec.pressure = pressure;
  spec.temperature = temperature;
  return net.addChamber(spec);
}
} // namespace

TEST_CASE("The analytic Jacobian matches finite differences for a real gas",
          "[gas][network][jacobian][real-gas]") {
  ChamberNetwork net(nitroglycerin(), FlowMode::consistent);
  const int a = vessel(net, "a", 0.002, 8e9, 3300.0);
  const int b = vessel(net, "b", 0.001, 7.6e9, 3000.0); // subsonic between a and b
  const int c = vessel(net, "c", 0.001, 1e9, 3000.0);
  connect(net, a, b, duct(1e-5, 0.05, 0.03));
  connect(net, b, c, duct(2e-5));                                // choked
  connect(net, c, hotReservoir(net, 1.3e9, 3000.0), duct(1e-5)); // reversed, subsonic
  const auto y = net.initialState();
  CHECK(net.chamberState(a, 0.0, y).density > 1000.0); // a rho^3 > 1: far from the perfect gas
  CHECK_FALSE(net.conduitFlow(0, 0.0, y).choked);
  CHECK(net.conduitFlow(1, 0.0, y).choked);
  CHECK(net.conduitFlow(2, 0.0, y).massFlow < 0.0);
  CHECK_FALSE(net.conduitFlow(2, 0.0, y).choked);
  // The flux now also depends on the upstream ln Z, whose derivative enters d(mdot)/d(m, U).
  checkJacobian(net, y, 1e-4);
}

TEST_CASE("The analytic Jacobian matches finite differences for a Noble-Abel gas",
          "[gas][network][jacobian][real-gas]") {
  // Covolume 4e-4 m^3/kg: b rho ~ 0.3-0.6 in these vessels.
  ChamberNetwork net(std::make_shared<NobleAbelEos>(1.25, 300.0, 4e-4), FlowMode::consistent);
  const int a = vessel(net, "a", 0.002, 1.5e9, 3300.0);
  const int b = vessel(net, "b", 0.001, 1.4e9, 3000.0); // subsonic between a and b
  const int c = vessel(net, "c", 0.001, 3e8, 3000.0);
  connect(net, a, b, duct(1e-5));
  connect(net, b, c, duct(2e-5));                                // choked
  connect(net, c, hotReservoir(net, 3.5e8, 3000.0), duct(1e-5)); // reversed, subsonic
  const auto y = net.initialState();
  CHECK(net.chamberState(a, 0.0, y).density * 4e-4 > 0.3);
  CHECK_FALSE(net.conduitFlow(0, 0.0, y).choked);
  CHECK(net.conduitFlow(1, 0.0, y).choked);
  CHECK(net.conduitFlow(2, 0.0, y).massFlow < 0.0);
  checkJacobian(net, y, 1e-4);
}

TEST_CASE("A real-gas vessel vents at the real-gas solver's flux and conserves mass and energy",
          "[gas][network][real-gas]") {
  const auto eos = nitroglycerin();
  ChamberNetwork net(eos, FlowMode::consistent);
  const double area = 1e-6;
  const int v = vessel(net, "borehole", 1e-3, 1e10, 3300.0);
  connect(net, v, reservoir(net, 101325.0), duct(area));
  const auto y0 = net.initialState();
  const ChamberState s = net.chamberState(v, 0.0, y0);
  const RealGasConduit direct(duct(area), *eos, s.density, s.temperature, FlowMode::consistent);
  const ConduitFlow flow = net.conduitFlow(0, 0.0, y0);
  CHECK(flow.choked);
  // The table's interpolation error in ln Z (<= 1e-5, RealGasConduitTest) with 2x margin.
  CHECK_THAT(flow.massFlow,
             WithinRel(area * direct.isentrope().referenceMassFlux() * direct.choking().massFlux, 2e-5));
  // 3.37x the perfect-gas choked flux of the same chamber (Example 3's state).
  CHECK(flow.massFlow / (area * s.density * s.soundSpeed *
                         conduitChoking(duct(area), 1.15, FlowMode::consistent).massFlux) ==
        Approx(3.37).margin(5e-3));
  IntegratorOptions options;
  options.relativeTolerance = 1e-8;
  options.absoluteTolerance = 1e-10;
  NetworkIntegrator integrator(net, options);
  integrator.advanceTo(0.5);
  const NetworkBalance b = net.balance(integrator.time(), integrator.state());
  CHECK(net.chamberState(v, integrator.time(), integrator.state()).density <
        1000.0); // from 1600: through ~30 columns of ln Z
  // Mass and energy leave only through the vent accumulators: linear invariants, round-off.
  CHECK(b.massError() < 1e-12);
  CHECK(b.energyError() < 1e-12);
}
