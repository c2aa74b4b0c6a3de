#include "blast/calib/Calibration.h"

#include "MockEvaluator.h"
#include "blast/core/Error.h"

#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

using namespace blast::calib;

namespace {
// Isentropic blowdown of a vessel through a choked orifice, in closed form:
//   P(t) = P0 (1 + (gamma - 1)/2 k t)^(-2 gamma / (gamma - 1)),
// with the rate k proportional to the orifice area. Both gamma (the shape) and the area (the
// time scale) are identifiable from one curve.
double blowdown(double t, double gamma, double area) {
  const double k = area * 1.0e6; // 1/s: k t reaches 4 by the end of the reference
  return 1.0e6 * std::pow(1.0 + 0.5 * (gamma - 1.0) * k * t, -2.0 * gamma / (gamma - 1.0));
}

const char *kModel = R"(eos:
  gamma: 1.4
chambers:
  - name: vessel
    volume: 1.0e-3
conduits:
  - name: orifice
    inlet_area: 1.0e-4
charges:
  - mass: 0.01
)";

RunResult blowdownRun(const std::map<std::string, double> &p) {
  RunResult result;
  const double gamma = p.at("eos.gamma");
  const double area = p.at("conduits.orifice.inlet_area");
  if (gamma > 1.62) {
    // Stands for a solver failure in part of the parameter space.
    result.status = RunStatus::Failed;
    result.message = "solver failure (mock)";
    return result;
  }
  result.status = RunStatus::Ok;
  Series pressure{{}, "Pa"};
  Series work{{}, "J"};
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.02 * i / 200;
    result.output.time.push_back(t);
    pressure.values.push_back(blowdown(t, gamma, area));
    // A scalar that depends on the case's charge mass: max = 1e5 m gamma.
    work.values.push_back(1.0e5 * p.at("charges.0.mass") * gamma * (1.0 - std::exp(-100.0 * t)));
  }
  result.output.series[{"pressure", "vessel"}] = pressure;
  result.output.series[{"work", ""}] = work;
  return result;
}

struct Setup {
  test::TempDir dir;
  std::string calibration;
  // Reference made with gamma = 1.25, area = 2e-4.
  explicit Setup(const std::string &algorithm, const std::string &extra = "") {
    dir.write("model.yaml", kModel);
    std::ostringstream csv;
    csv << "time [s],pressure [Pa]\n";
    for (int i = 1; i <= 40; ++i) {
      const double t = 0.0005 * i;
      csv << t << "," << blowdown(t, 1.25, 2.0e-4) << "\n";
    }
    dir.write("ref.csv", csv.str());
    calibration = dir.write("calib.yaml", R"(model: model.yaml
parameters:
  - {path: eos.gamma, lower: 1.1, upper: 1.67, initial: 1.4}
  - {path: conduits.orifice.inlet_area, lower: 1.0e-5, upper: 1.0e-3, initial: 1.0e-4, scale: log}
targets:
  - {name: vessel pressure, csv: ref.csv, value_column: pressure, variable: pressure, entry: vessel}
)" + extra + "algorithm: " + algorithm + "\nmax_evaluations: 400\nrelative_tolerance: 1.0e-10\n");
  }
};

std::string slurp(const std::filesystem::path &path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}
} // namespace

TEST_CASE("Calibration recovers the parameters of an analytic blowdown and writes its outputs",
          "[calib][calibration]") {
  for (const std::string algorithm : {"bobyqa", "direct-l"}) {
    const Setup setup(algorithm);
    const auto spec = CalibrationSpec::load(setup.calibration);
    test::AnalyticEvaluator evaluator(
        {{"eos.gamma", 1.4}, {"conduits.orifice.inlet_area", 1e-4}, {"charges.0.mass", 0.01}}, blowdownRun);
    Calibration calibration(spec, evaluator, nullptr);
    const auto result = calibration.run();
    INFO(algorithm << ": " << result.optimizer.stopReason);
    REQUIRE(result.best.ok);
    // The reference is exact (no noise), so the optimum is the truth up to the optimiser's
    // tolerance; 1e-4 relative is far above what 1e-10 on the unit parameters leaves.
    CHECK(result.best.parameters[0] == Approx(1.25).epsilon(1e-4));
    CHECK(result.best.parameters[1] == Approx(2.0e-4).epsilon(1e-4));
    CHECK(result.best.objective < 1e-10);
    CHECK(result.initial.objective > 1e-2);

    const auto out = setup.dir.path() / ("out-" + algorithm);
    calibration.writeOutputs(result, out.string());
    const YAML::Node best = YAML::LoadFile((out / "best.yaml").string());
    CHECK(best["eos"]["gamma"].as<double>() == Approx(result.best.parameters[0]).epsilon(1e-9));
    CHECK(best["conduits"][0]["name"].as<std::string>() == "orifice");
    CHECK(best["conduits"][0]["inlet_area"].as<double>() == Approx(result.best.parameters[1]).epsilon(1e-9));
    const std::string history = slurp(out / "history.csv");
    CHECK(static_cast<std::size_t>(std::count(history.begin(), history.end(), '\n')) ==
          result.history.size() + 1);
    CHECK_THAT(history,
               Catch::StartsWith("evaluation,phase,eos.gamma,conduits.orifice.inlet_area,objective"));
    const std::string curves = slurp(out / "curves.csv");
    CHECK(static_cast<std::size_t>(std::count(curves.begin(), curves.end(), '\n')) == 41);
    CHECK_THAT(slurp(out / "report.md"), Catch::Contains("eos.gamma"));
    CHECK_THAT(slurp(out / "sensitivity.csv"), Catch::Contains("correlation eos.gamma"));
    // Exact data: zero residuals, so standard errors near zero.
    REQUIRE(result.sensitivity.ok);
    CHECK(result.sensitivity.standardErrors[0] < 1e-3);
  }
}

TEST_CASE("Failed evaluations are penalised and the search goes on", "[calib][calibration]") {
  // DIRECT-L samples the whole box, including gamma > 1.62 where the mock model fails.
  const Setup setup("direct-l");
  const auto spec = CalibrationSpec::load(setup.calibration);
  test::AnalyticEvaluator evaluator(
      {{"eos.gamma", 1.4}, {"conduits.orifice.inlet_area", 1e-4}, {"charges.0.mass", 0.01}}, blowdownRun);
  Calibration calibration(spec, evaluator, nullptr);
  const auto result = calibration.run();
  const auto failures = std::count_if(result.history.begin(), result.history.end(),
                                      [](const HistoryEntry &e) { return !e.ok; });
  CHECK(failures > 0);
  for (const auto &entry : result.history) {
    if (!entry.ok) {
      CHECK(entry.objective == spec.failurePenalty);
    }
  }
  REQUIRE(result.best.ok);
  CHECK(result.best.parameters[0] == Approx(1.25).epsilon(1e-4));
}

TEST_CASE("A model that rejects the initial input aborts the calibration", "[calib][calibration]") {
  const Setup setup("bobyqa");
  const auto spec = CalibrationSpec::load(setup.calibration);
  test::AnalyticEvaluator evaluator({}, [](const std::map<std::string, double> &) {
    RunResult result;
    result.status = RunStatus::BadInput;
    result.message = "model.yaml:3: key 'eos.gamma': value out of range";
    return result;
  });
  Calibration calibration(spec, evaluator, nullptr);
  CHECK_THROWS_AS(calibration.run(), blast::InputError);
  CHECK_THROWS_WITH(calibration.run(), Catch::Contains("rejects its input") && Catch::Contains("eos.gamma"));
}

TEST_CASE("A reference in other units than the model's series is bad input found at once",
          "[calib][calibration]") {
  // The reference in kPa against a pressure in Pa: every evaluation would fail; the first stops it.
  const Setup setup("bobyqa");
  (void)setup.dir.write("ref.csv", "time [s],pressure [kPa]\n0.001,900\n0.002,800\n");
  const auto spec = CalibrationSpec::load(setup.calibration);
  test::AnalyticEvaluator evaluator(
      {{"eos.gamma", 1.4}, {"conduits.orifice.inlet_area", 1e-4}, {"charges.0.mass", 0.01}}, blowdownRun);
  Calibration calibration(spec, evaluator, nullptr);
  CHECK_THROWS_AS(calibration.run(), blast::InputError);
  CHECK_THROWS_WITH(calibration.run(), Catch::Contains("[kPa]") && Catch::Contains("[Pa]"));
}

TEST_CASE("Scalar targets run one model per case, in parallel, and fit all cases", "[calib][calibration]") {
  // max work = 1e5 m gamma (1 - e^-2) for charges m = 5, 10, 15 g; references made with
  // gamma = 1.3, so the fit must return gamma = 1.3 and zero misfit.
  const double f = 1.0 - std::exp(-2.0);
  std::ostringstream cases;
  for (const double mass : {0.005, 0.010, 0.015}) {
    cases << "      - {name: m" << mass << ", set: {charges.0.mass: " << mass
          << "}, value: " << 1e5 * mass * 1.3 * f << "}\n";
  }
  test::TempDir dir;
  dir.write("model.yaml", kModel);
  const std::string file =
      dir.write("calib.yaml", "model: model.yaml\n"
                              "parameters:\n"
                              "  - {path: eos.gamma, lower: 1.1, upper: 1.6, initial: 1.5}\n"
                              "targets:\n"
                              "  - name: work\n"
                              "    statistic: max\n"
                              "    variable: work\n"
                              "    cases:\n" +
                                  cases.str() + "algorithm: bobyqa\nrelative_tolerance: 1e-12\n");
  const auto spec = CalibrationSpec::load(file);
  std::mutex mutex;
  std::set<std::thread::id> threads;
  test::AnalyticEvaluator evaluator(
      {{"eos.gamma", 1.4}, {"conduits.orifice.inlet_area", 1e-4}, {"charges.0.mass", 0.01}},
      [&](const std::map<std::string, double> &p) {
        {
          const std::lock_guard lock(mutex);
          threads.insert(std::this_thread::get_id());
        }
        // Long enough that both workers take a case.
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        return blowdownRun(p);
      });
  Calibration calibration(spec, evaluator, nullptr);
  const auto result = calibration.run();
  REQUIRE(result.best.ok);
  CHECK(calibration.objective().runs().size() == 3);
  CHECK(result.best.parameters[0] == Approx(1.3).epsilon(1e-6));
  CHECK(evaluator.runs == result.modelRuns);
  CHECK(threads.size() >= 2); // jobs: 2 by default
  // One parameter, three residuals: 2 degrees of freedom for the sensitivity.
  CHECK(result.sensitivity.degreesOfFreedom == 2);
}
