// Cracks with Reynolds-number friction inside the chamber network: the analytic Jacobian, the
// bound on the near-equilibrium regularisation of constant-friction conduits, conservation, and
// the model-file keys with their checks.
#include "JacobianCheck.h"
#include "TestCaseFolder.h"
#include "blast/core/Error.h"
#include "blast/gas/ChamberNetwork.h"
#include "blast/gas/ConduitSolver.h"
#include "blast/gas/GasRun.h"
#include "blast/gas/IdealGas.h"
#include "blast/gas/NetworkIntegrator.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

using namespace blast::gas;

namespace {
int vessel(ChamberNetwork &net, const std::string &name, double volume, double pressure,
           double temperature = 300.0) {
  ChamberSpec spec;
  spec.name = name;
  spec.volume = volume;
  spec.pressure = pressure;
  spec.temperature = temperature;
  return net.addChamber(spec);
}

// A slit crack of aperture w, width W and length L with f = 96/Re.
int crack(ChamberNetwork &net, int from, int to, double aperture, double width, double length) {
  ConduitSpec spec;
  spec.name = std::string("crack").append(std::to_string(net.conduitCount()));
  spec.from = from;
  spec.to = to;
  spec.geometry = {aperture * width, aperture * width, length, slitHydraulicDiameter(aperture), 0.0};
  spec.friction = {FrictionModel::reynolds, 0.0, slitLaminarConstant};
  return net.addConduit(spec);
}

} // namespace

TEST_CASE("crack network: the analytic Jacobian matches finite differences with viscous cracks",
          "[gas][network][friction]") {
  ChamberNetwork net(std::make_shared<IdealGas>(1.4, 287.0), FlowMode::consistent);
  const int a = vessel(net, "a", 1e-4, 3e5, 500.0);
  const int b = vessel(net, "b", 1e-4, 2.5e5, 300.0);
  const int c = vessel(net, "c", 1e-4, 1e5, 300.0);
  crack(net, a, b, 5e-5, 0.01, 0.02); // laminar, subsonic
  crack(net, c, b, 2e-4, 0.01, 0.05); // reversed
  crack(net, a, c, 1e-3, 0.01, 0.01); // choked
  const auto y = net.initialState();
  CHECK_FALSE(net.conduitFlow(0, 0.0, y).choked);
  CHECK(net.conduitFlow(1, 0.0, y).massFlow < 0.0);
  CHECK(net.conduitFlow(2, 0.0, y).choked);
  // The viscous flux slope carries a one-sided difference in f of 1e-6 relative: 1e-5.
  blast::gas::testing::checkJacobian(net, y, 1e-5);
}

namespace {
// The worst case of a conduit's linear band: an orifice (no friction) at a gamma close to 1, Phi ~
// sqrt(2/gamma) s. The largest change of Phi against the exact orifice within the band and outside.
struct BandError {
  double inside = 0.0;
  double outside = 0.0;
};
BandError bandError(double gamma, double band) {
  ChamberNetwork net(std::make_shared<IdealGas>(gamma, 287.0), FlowMode::consistent);
  const int a = vessel(net, "a", 1e-3, 1e5);
  const double area = 1e-6;
  ConduitSpec spec;
  spec.name = "orifice";
  spec.from = a;
  spec.to = vessel(net, "b", 1e-3, 1e5);
  spec.geometry = {area, area, 0.0, 0.0, 0.0};
  spec.linearFlowDeficit = band;
  const int k = net.addConduit(spec);
  BandError error;
  for (double deficit = 1e-9; deficit < 0.5; deficit *= 1.2) {
    auto y = net.initialState();
    y[2] *= 1.0 - deficit; // chamber b: mass and energy scaled at fixed T -> P scaled
    y[3] *= 1.0 - deficit;
    const ChamberState up = net.chamberState(a, 0.0, y);
    const ChamberState down = net.chamberState(1, 0.0, y);
    const double exact =
        solveConduit(spec.geometry, gamma, down.pressure / up.pressure, FlowMode::consistent).massFlux;
    const double network = net.conduitFlow(k, 0.0, y).massFlow / (area * up.density * up.soundSpeed);
    double &worst = deficit < band ? error.inside : error.outside;
    worst = std::max(worst, std::abs(network - exact));
  }
  return error;
}
} // namespace

TEST_CASE("crack network: the near-equilibrium regularisation changes Phi by less than 1e-3",
          "[gas][network][friction]") {
  const BandError error = bandError(1.05, ConduitSpec{}.linearFlowDeficit);
  // c sqrt(delta)/4 = sqrt(2/1.05) sqrt(4e-6)/4 = 6.9e-4 in theory; plus the table's 1e-7.
  CHECK(error.inside < 1e-3);
  CHECK(error.inside > 1e-4); // the regularisation is there (else the bound would be vacuous)
  CHECK(error.outside < 1e-6);
}

TEST_CASE("crack network: the crack conduits' wider band changes Phi by less than its bound",
          "[gas][network][friction]") {
  const double gamma = 1.05;
  const BandError error = bandError(gamma, kCrackLinearFlowDeficit);
  // c sqrt(delta)/4 with c = sqrt(2/gamma): 1.09e-2 at delta = 1e-3, to leading order in delta
  // (the next order adds 0.3 % at delta = 1e-2, measured).
  const double bound = std::sqrt(2.0 / gamma) * std::sqrt(kCrackLinearFlowDeficit) / 4.0;
  CHECK(error.inside < 1.01 * bound);
  CHECK(error.inside > 0.5 * bound);
  // Outside the band the flux is the conduit's own (the table's error only).
  CHECK(error.outside < 1e-6);
}

TEST_CASE("crack network: vessels equalising through a laminar crack conserve mass and energy",
          "[gas][network][friction]") {
  ChamberNetwork net(std::make_shared<IdealGas>(1.4, 287.0), FlowMode::consistent);
  const int a = vessel(net, "a", 1e-5, 2e5);
  const int b = vessel(net, "b", 1e-5, 1e5);
  crack(net, a, b, 2e-5, 0.01, 0.05);
  IntegratorOptions options;
  options.relativeTolerance = 1e-10;
  options.absoluteTolerance = 1e-12;
  NetworkIntegrator integrator(net, options);
  const auto y0 = net.initialState();
  double previous = 1e5;
  for (const double t : {0.1, 0.3, 1.0, 3.0}) {
    integrator.advanceTo(t);
    const auto y = integrator.state();
    const double difference = net.chamberState(a, t, y).pressure - net.chamberState(b, t, y).pressure;
    CHECK(difference > 0.0);
    CHECK(difference < previous); // laminar: no overshoot
    previous = difference;
    // A closed system: mass and energy are linear invariants, to round-off.
    CHECK(y[0] + y[2] == Approx(y0[0] + y0[2]).epsilon(1e-13));
    CHECK(y[1] + y[3] == Approx(y0[1] + y0[3]).epsilon(1e-13));
  }
}

namespace {

const char *kCrackModel = R"(title: crack
eos: {model: ideal-gas, gamma: 1.4, gas_constant: 287.0}
viscosity: {model: sutherland}
chambers:
  - {name: v, volume: 1.0e-5, pressure: 2.0e5}
  - {name: out, reservoir: true}
conduits:
  - {name: c, from: v, to: out, inlet_area: 2.0e-7, length: 0.05, hydraulic_diameter: 4.0e-5,
     friction_model: reynolds, cross_section: slit, roughness: 1.0e-6}
solver: {end_time: 0.01}
output: {interval: 0.005}
)";

std::string errorOf(const std::string &text) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("blast_crack_model_test_" + blast::test::testCaseFolder());
  std::filesystem::create_directories(dir);
  const auto path = dir / "crack.yaml";
  std::ofstream(path) << text;
  try {
    GasRunOptions options;
    options.outputDirectory = (dir / "out").string();
    options.quiet = true;
    (void)runGasModel(blast::io::InputNode::loadFile(path.string()), options);
  } catch (const blast::InputError &e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string text, const std::string &from, const std::string &to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

} // namespace

TEST_CASE("crack model file: friction_model, roughness, cross_section and viscosity are checked",
          "[gas][model][input][friction]") {
  CHECK(errorOf(kCrackModel).empty());
  const auto rough = errorOf(replaced(kCrackModel, "roughness: 1.0e-6", "roughness: 1.0e-4"));
  CHECK_THAT(rough, Catch::Contains("crack.yaml:9") && Catch::Contains("conduits[0].roughness") &&
                        Catch::Contains("[0, 2e-05]") && Catch::Contains("m"));
  const auto section = errorOf(replaced(kCrackModel, "cross_section: slit", "cross_section: square"));
  CHECK_THAT(section, Catch::Contains("conduits[0].cross_section") && Catch::Contains("circular, slit"));
  const auto both = errorOf(replaced(kCrackModel, "roughness: 1.0e-6", "roughness: 1.0e-6, friction: 0.02"));
  CHECK_THAT(both, Catch::Contains("conduits[0].friction") && Catch::Contains("friction_model: reynolds"));
  const auto model = errorOf(replaced(kCrackModel, "friction_model: reynolds", "friction_model: moody"));
  CHECK_THAT(model, Catch::Contains("conduits[0].friction_model") && Catch::Contains("constant, reynolds"));
  const auto mu = errorOf(replaced(kCrackModel, "{model: sutherland}", "{model: constant, value: -1}"));
  CHECK_THAT(mu, Catch::Contains("crack.yaml:3") && Catch::Contains("viscosity.value") &&
                     Catch::Contains("(0, 1)") && Catch::Contains("Pa s"));
  const auto law = errorOf(replaced(kCrackModel, "{model: sutherland}", "{model: power}"));
  CHECK_THAT(law, Catch::Contains("viscosity.model") && Catch::Contains("constant, sutherland"));
  const auto unknown = errorOf(replaced(kCrackModel, "{model: sutherland}", "{model: sutherland, mu: 1}"));
  CHECK_THAT(unknown, Catch::Contains("viscosity.mu") && Catch::Contains("unknown key"));
}
