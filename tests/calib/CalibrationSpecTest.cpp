#include "blast/calib/CalibrationSpec.h"

#include "MockEvaluator.h"
#include "blast/calib/Objective.h"
#include "blast/core/Error.h"

#include <catch2/catch.hpp>

using namespace blast::calib;
using blast::InputError;

namespace {
const char *kModel = R"(eos:
  model: ideal-gas
  gamma: 1.4
  gas_constant: 287.0
chambers:
  - name: vessel
    volume: 1.0e-3
    pressure: 1.0e6
  - name: atmosphere
    reservoir: true
conduits:
  - name: orifice
    from: vessel
    to: atmosphere
    inlet_area: 1.0e-5
    friction: 0.02
charges:
  - chamber: vessel
    mass: 0.01
solver:
  end_time: 0.2
)";

const char *kCsv = "time [s],pressure [Pa]\n0.0,1.0e6\n0.001,8.0e5\n0.002,6.5e5\n";

// A valid calibration file; each test breaks one thing in it.
std::string calibrationText() {
  return R"(model: model.yaml
parameters:
  - path: eos.gamma
    lower: 1.1
    upper: 1.67
    initial: 1.3
  - path: conduits.orifice.friction
    lower: 1.0e-3
    upper: 0.1
    scale: log
targets:
  - name: vessel pressure
    csv: ref.csv
    time_column: time
    value_column: pressure [Pa]
    variable: pressure
    entry: vessel
    window: [0.0, 0.0015]
    weight: 2.0
  - name: peak
    statistic: max
    variable: pressure
    entry: vessel
    cases:
      - name: small
        set: {charges.0.mass: 0.005}
        value: 5.0e5
      - name: large
        set: {charges.0.mass: 0.015}
        value: 1.5e6
set:
  solver.end_time: 0.05
algorithm: crs2
max_evaluations: 123
relative_tolerance: 1.0e-5
max_seconds: 60
jobs: 2
)";
}

std::string replaced(std::string text, const std::string &from, const std::string &to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

struct Files {
  test::TempDir dir;
  Files() {
    dir.write("model.yaml", kModel);
    dir.write("ref.csv", kCsv);
  }
  std::string calibration(const std::string &text) const { return dir.write("calib.yaml", text); }
};
} // namespace

TEST_CASE("A calibration file is read with every key", "[calib][spec]") {
  const Files files;
  const auto spec = CalibrationSpec::load(files.calibration(calibrationText()));
  REQUIRE(spec.parameters.size() == 2);
  CHECK(spec.parameters[0].path == "eos.gamma");
  CHECK(spec.parameters[0].initial == 1.3);
  // No initial: the model's own value.
  CHECK(spec.parameters[1].initial == 0.02);
  CHECK(spec.parameters[1].scale == Scale::Log);
  REQUIRE(spec.curves.size() == 1);
  CHECK(spec.curves[0].residualCount() == 2); // the window drops t = 0.002
  CHECK(spec.curves[0].units() == "Pa");
  CHECK(spec.curves[0].key().entry == "vessel");
  REQUIRE(spec.scalars.size() == 1);
  REQUIRE(spec.scalars[0].cases().size() == 2);
  CHECK(spec.scalars[0].cases()[1].overrides == Overrides{{"charges.0.mass", 0.015}});
  CHECK(spec.optimizer.algorithm == Algorithm::Crs2);
  CHECK(spec.optimizer.maxEvaluations == 123);
  CHECK(spec.optimizer.maxSeconds == 60.0);
  CHECK(spec.modelPath == (files.dir.path() / "model.yaml").string());
  CHECK(spec.fixed == Overrides{{"solver.end_time", 0.05}});
  // Every run gets the fixed overrides first, then the fitted parameters, then its case's.
  const Objective objective(spec.parameters, spec.curves, spec.scalars, spec.failurePenalty, spec.fixed);
  const std::vector<double> x{1.3, 0.02};
  const auto requests = objective.requests(x);
  REQUIRE(requests.size() == 3); // the base run (curve) and two cases
  CHECK(requests[0].overrides ==
        Overrides{{"solver.end_time", 0.05}, {"eos.gamma", 1.3}, {"conduits.orifice.friction", 0.02}});
  CHECK(requests[2].overrides.back() == std::pair<std::string, double>{"charges.0.mass", 0.015});
}

TEST_CASE("Bad calibration files end with an InputError naming file, line and key", "[calib][spec]") {
  const Files files;
  auto fails = [&](const std::string &text, const std::string &key, const std::string &words) {
    try {
      (void)CalibrationSpec::load(files.calibration(text));
      FAIL("no error for key " << key);
    } catch (const InputError &e) {
      INFO(e.what());
      CHECK(e.key() == key);
      CHECK(e.line() > 0);
      CHECK(e.file() == (files.dir.path() / "calib.yaml").string());
      CHECK_THAT(std::string(e.what()), Catch::Contains(words));
    }
  };
  SECTION("unknown parameter path") {
    fails(replaced(calibrationText(), "conduits.orifice.friction", "conduits.muzzle.friction"),
          "parameters[1].path", "unknown parameter path");
    // A key its mapping leaves out may be one at its default: it needs an initial value (the
    // model's first run refuses it if it does not know it; tests/calib/TwinExperimentTest.cpp).
    fails(replaced(replaced(calibrationText(), "eos.gamma", "eos.gama"), "    initial: 1.3\n", ""),
          "parameters[0].path", "give the parameter an initial value");
    CHECK_NOTHROW(
        CalibrationSpec::load(files.calibration(replaced(calibrationText(), "eos.gamma", "eos.gama"))));
  }
  SECTION("bounds that exclude the initial value") {
    fails(replaced(calibrationText(), "initial: 1.3", "initial: 1.8"), "parameters[0].initial",
          "[1.1, 1.67]");
    fails(replaced(calibrationText(), "upper: 1.67", "upper: 1.0"), "parameters[0].upper", "out of range");
    // No initial value and the model's value is outside the bounds.
    fails(replaced(calibrationText(), "upper: 0.1", "upper: 0.01"), "parameters[1].path",
          "outside the bounds");
  }
  SECTION("a CSV without the named column") {
    fails(replaced(calibrationText(), "value_column: pressure [Pa]", "value_column: density"),
          "targets[0].value_column", "no column 'density'");
    fails(replaced(calibrationText(), "time_column: time", "time_column: t"), "targets[0].time_column",
          "no column 't'");
    fails(replaced(calibrationText(), "csv: ref.csv", "csv: missing.csv"), "targets[0].csv", "cannot open");
  }
  SECTION("a reference column without a unit") {
    const Files unitless;
    unitless.dir.write("ref.csv", "time [s],pressure\n0.0,1.0e6\n0.001,8.0e5\n0.002,6.5e5\n");
    try {
      (void)CalibrationSpec::load(unitless.calibration(
          replaced(calibrationText(), "value_column: pressure [Pa]", "value_column: pressure")));
      FAIL("no InputError");
    } catch (const InputError &e) {
      CHECK_THAT(e.what(), Catch::Contains("targets[0].value_column") && Catch::Contains("has no unit"));
    }
  }
  SECTION("other mistakes") {
    fails(replaced(calibrationText(), "lower: 1.0e-3", "lower: 0.0"), "parameters[1].lower", "log scale");
    fails(replaced(calibrationText(), "algorithm: crs2", "algorithm: simplex"), "algorithm", "bobyqa");
    fails(replaced(calibrationText(), "jobs: 2", "jobs: 2\ncolour: red"), "colour", "unknown key");
    fails(replaced(calibrationText(), "{charges.0.mass: 0.005}", "{charges.3.mass: 0.005}"),
          "targets[1].cases[0].set.charges.3.mass", "unknown parameter path");
    fails(replaced(calibrationText(), "{charges.0.mass: 0.005}", "{eos.gamma: 1.2}"),
          "targets[1].cases[0].set.eos.gamma", "fitted parameter");
    fails(replaced(calibrationText(), "statistic: max", "statistic: mean"), "targets[1].statistic",
          "integral");
    fails(replaced(calibrationText(), "window: [0.0, 0.0015]", "window: [0.5, 0.6]"), "targets[0].csv",
          "window");
    fails(replaced(calibrationText(), "model: model.yaml", "model: nowhere.yaml"), "model", "cannot open");
    fails(replaced(calibrationText(), "solver.end_time: 0.05", "eos.gamma: 1.2"), "set.eos.gamma",
          "fitted parameter");
    fails(replaced(calibrationText(), "solver.end_time: 0.05", "solvr.end_time: 0.05"), "set.solvr.end_time",
          "unknown parameter path");
  }
}
