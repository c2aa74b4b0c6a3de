// Twin experiment with the real model: a reference curve is made by running `blastfdem` on
// models/vessel-blowdown.yaml with known parameters; the calibration starts from perturbed
// values and must recover the known ones.
#include "MockEvaluator.h"
#include "blast/calib/Calibration.h"
#include "blast/calib/SubprocessEvaluator.h"

#include <catch2/catch.hpp>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace blast::calib;

namespace {
const std::string kExecutable = BLASTFDEM_EXECUTABLE;

std::string sourceDir() {
  const char *dir = std::getenv("BLAST_SOURCE_DIR");
  return dir != nullptr ? dir : BLAST_SOURCE_DIR_FALLBACK;
}

// The known parameters: gamma = 1.4 and a nozzle area of 1e-4 m^2 (the model's values).
constexpr double kGamma = 1.4;
constexpr double kArea = 1.0e-4;

struct Twin {
  test::TempDir dir;
  std::string model = sourceDir() + "/models/vessel-blowdown.yaml";
  std::string calibration;

  Twin(const std::string &algorithm, int budget, const std::string &extra = "") {
    SubprocessEvaluator evaluator(kExecutable, model, dir.path().string());
    const RunResult reference = evaluator.run({{"eos.gamma", kGamma}, {"conduits.nozzle.inlet_area", kArea}},
                                              {{"pressure", "vessel"}, {"temperature", "vessel"}});
    REQUIRE(reference.status == RunStatus::Ok);
    for (const auto &[variable, units] : {std::pair{"pressure", "Pa"}, std::pair{"temperature", "K"}}) {
      std::ostringstream csv;
      csv.precision(17);
      csv << "time [s]," << variable << " [" << units << "]\n";
      const auto &values = reference.output.at({variable, "vessel"}).values;
      for (std::size_t i = 0; i < values.size(); i += 2) {
        csv << reference.output.time[i] << "," << values[i] << "\n";
      }
      dir.write(std::string("reference-") + variable + ".csv", csv.str());
    }
    calibration = dir.write("twin.yaml", "model: " + model + R"(
parameters:
  - {path: eos.gamma, lower: 1.1, upper: 1.67, initial: 1.25}
  - {path: conduits.nozzle.inlet_area, lower: 2.0e-5, upper: 5.0e-4, initial: 1.6e-4, scale: log}
targets:
  - {name: vessel pressure, csv: reference-pressure.csv, value_column: pressure, variable: pressure, entry: vessel}
  - {name: temperature, csv: reference-temperature.csv, value_column: temperature, variable: temperature, entry: vessel}
relative_tolerance: 1.0e-6
jobs: 2
algorithm: )" + algorithm +
                                             "\nmax_evaluations: " + std::to_string(budget) + "\n" + extra);
  }

  void check() const {
    const auto spec = CalibrationSpec::load(calibration);
    SubprocessEvaluator evaluator(kExecutable, spec.modelPath, dir.path().string());
    Calibration run(spec, evaluator, nullptr);
    const CalibrationResult result = run.run();
    INFO(result.optimizer.stopReason << "; " << result.history.size() << " evaluations in " << result.seconds
                                     << " s (" << result.evaluationsPerSecond() << " evaluations/s)");
    std::printf(
        "twin %s: gamma %.8f area %.8e objective %.3e, %zu evaluations in %.2f s = %.1f evaluations/s\n",
        Optimizer::name(spec.optimizer.algorithm).c_str(), result.best.parameters.at(0),
        result.best.parameters.at(1), result.best.objective, result.history.size(), result.seconds,
        result.evaluationsPerSecond());
    REQUIRE(result.best.ok);
    // The reference is the model itself at the known values, sampled on its own output
    // records, so the optimum is exact; what is left is the integrator's tolerance (1e-9
    // relative) and the optimiser's (1e-6 on the unit parameters). 1e-4 relative leaves a
    // wide margin over both yet is 1000x below the perturbation (10-60 %).
    CHECK(result.best.parameters[0] == Approx(kGamma).epsilon(1e-4));
    CHECK(result.best.parameters[1] == Approx(kArea).epsilon(1e-4));
    CHECK(result.initial.objective > 1e3 * result.best.objective);
    run.writeOutputs(result, (dir.path() / "out").string());
    CHECK(std::filesystem::exists(dir.path() / "out" / "best.yaml"));
    // The temporary run directories are all removed.
    int left = 0;
    for (const auto &entry : std::filesystem::directory_iterator(dir.path())) {
      left += entry.path().filename().string().rfind("blastfdem-calib-", 0) == 0 ? 1 : 0;
    }
    CHECK(left == 0);
  }
};
} // namespace

TEST_CASE("Twin experiment on the vessel blowdown, local algorithm (BOBYQA)", "[calib][twin]") {
  Twin("bobyqa", 150).check();
}

TEST_CASE("slow: Twin experiment on the vessel blowdown, global algorithm (DIRECT-L + polish)",
          "[calib][twin]") {
  Twin("direct-l", 300).check();
  // Two concurrent DIRECT-L searches on the halves of the gamma range, then one polish.
  Twin("direct-l", 300, "islands: 2\n").check();
}

TEST_CASE("The subprocess evaluator reports failed and rejected runs", "[calib][twin]") {
  test::TempDir dir;
  const std::string model = sourceDir() + "/models/vessel-blowdown.yaml";
  SubprocessEvaluator evaluator(kExecutable, model, dir.path().string());
  const RunResult bad = evaluator.run({{"eos.gamma", -3.0}}, {{"pressure", "vessel"}});
  CHECK(bad.status == RunStatus::BadInput);
  CHECK_THAT(bad.message, Catch::Contains("gamma"));
  const RunResult unknown = evaluator.run({{"eos.nonsense", 1.0}}, {{"pressure", "vessel"}});
  CHECK(unknown.status == RunStatus::BadInput);
  // An entry the model does not write is the calibration file's mistake, at every point alike.
  const RunResult missing = evaluator.run({}, {{"pressure", "nowhere"}});
  CHECK(missing.status == RunStatus::BadInput);
  CHECK_THAT(missing.message, Catch::Contains("nowhere") && Catch::Contains("vessel"));
  const RunResult index = evaluator.run({}, {{"pressure", "0"}, {"mass_flow", "nozzle"}, {"work", ""}});
  CHECK(index.status == RunStatus::Ok);
  CHECK(index.output.at({"pressure", "0"}).units == "Pa");
  CHECK(index.output.at({"pressure", "0"}).values.front() == Approx(1.0e6));
  SubprocessEvaluator nothing("/nonexistent/blastfdem", model, dir.path().string());
  const RunResult notStarted = nothing.run({}, {});
  CHECK(notStarted.status == RunStatus::Failed);
  CHECK_THAT(notStarted.message, Catch::Contains("cannot start"));
}

TEST_CASE("The subprocess evaluator stops a run past its time limit", "[calib][twin]") {
  // A stand-in for a model run that hangs: it would sleep for a minute.
  test::TempDir dir;
  const std::string hanging = (dir.path() / "hanging-run").string();
  {
    std::ofstream script(hanging);
    script << "#!/bin/sh\nexec sleep 60\n";
  }
  std::filesystem::permissions(hanging, std::filesystem::perms::owner_all);
  SubprocessEvaluator evaluator(hanging, "model.yaml", dir.path().string(), 0.5);
  const auto start = std::chrono::steady_clock::now();
  const RunResult result = evaluator.run({}, {});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(result.status == RunStatus::Failed);
  CHECK_THAT(result.message, Catch::Contains("limit of 0.5 s") && Catch::Contains("max_run_seconds"));
  // Killed at 0.5 s; the bound leaves room for a loaded machine, far below the minute it would take.
  CHECK(seconds >= 0.5);
  CHECK(seconds < 10.0);
}

TEST_CASE("blastfdem calibrate ends with exit status 2 and a clear message on bad files", "[calib][cli]") {
  test::TempDir dir;
  const std::string model = sourceDir() + "/models/vessel-blowdown.yaml";
  dir.write("reference.csv", "time [s],pressure [Pa]\n0.0,1.0e6\n0.1,7.0e5\n");
  auto calibrate = [&](const std::string &parameter, const std::string &column) {
    const std::string file =
        dir.write("bad.yaml", "model: " + model + "\nparameters:\n  - " + parameter +
                                  "\ntargets:\n  - {csv: reference.csv, value_column: " + column +
                                  ", variable: pressure, entry: vessel}\n");
    const std::string log = (dir.path() / "stderr.txt").string();
    const std::string command = "'" + kExecutable + "' calibrate '" + file + "' -o '" +
                                (dir.path() / "out").string() + "' 2> '" + log + "'";
    const int status = std::system(command.c_str());
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    return std::pair{WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
  };
  SECTION("unknown parameter path") {
    const auto [status, message] =
        calibrate("{path: conduits.muzzle.friction, lower: 0, upper: 1, initial: 0.1}", "pressure");
    CHECK(status == 2);
    CHECK_THAT(message, Catch::Contains("bad.yaml:3") && Catch::Contains("unknown parameter path") &&
                            Catch::Contains("nozzle"));
  }
  SECTION("bounds that exclude the initial value") {
    const auto [status, message] =
        calibrate("{path: eos.gamma, lower: 1.1, upper: 1.3, initial: 1.4}", "pressure");
    CHECK(status == 2);
    CHECK_THAT(message, Catch::Contains("parameters[0].initial") && Catch::Contains("[1.1, 1.3]"));
  }
  SECTION("a CSV without the named column") {
    const auto [status, message] =
        calibrate("{path: eos.gamma, lower: 1.1, upper: 1.6, initial: 1.4}", "density");
    CHECK(status == 2);
    CHECK_THAT(message, Catch::Contains("targets[0].value_column") && Catch::Contains("'pressure [Pa]'"));
  }
  SECTION("a misspelt key, taken for one left at its default, is refused by the model's first run") {
    const auto [status, message] =
        calibrate("{path: eos.gama, lower: 1.1, upper: 1.6, initial: 1.4}", "pressure");
    CHECK(status == 2);
    CHECK_THAT(message, Catch::Contains("--set eos.gama=") && Catch::Contains("allowed here: gamma"));
    // Reported at the parameter that names it, not at `model`.
    CHECK_THAT(message, Catch::Contains("bad.yaml:3: key 'parameters[0].path': the model rejects its input"));
  }
  SECTION("a key left at its default is fitted from its initial value") {
    // vessel-blowdown.yaml leaves the nozzle's friction out (0): the search starts from 0.01.
    const auto [status, message] =
        calibrate("{path: conduits.nozzle.friction, lower: 0.0, upper: 0.05, initial: 0.01}", "pressure");
    CHECK(status == 0);
  }
  SECTION("a model that rejects the initial point") {
    // gamma = 1.0 passes the calibration file's bounds but not the EOS (gamma > 1).
    const auto [status, message] =
        calibrate("{path: eos.gamma, lower: 0.5, upper: 1.6, initial: 1.0}", "pressure");
    CHECK(status == 2);
    CHECK_THAT(message, Catch::Contains("rejects its input") && Catch::Contains("gamma"));
    CHECK_THAT(message, Catch::Contains("key 'parameters[0].initial'"));
  }
}
