// The model-file front end: every key checked, errors located, EOS sets found.
#include "blast/gas/GasModel.h"

#include "TestCaseFolder.h"
#include "blast/core/Error.h"
#include "blast/gas/GasRun.h"
#include "blast/io/HistoryFile.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace blast;

namespace {
const char *kValid = R"(title: test
eos: {model: ideal-gas, gamma: 1.4, gas_constant: 287.0}
chambers:
  - {name: v, volume: 0.01, pressure: 1.0e6}
  - {name: out, reservoir: true}
conduits:
  - {name: n, from: v, to: out, inlet_area: 1.0e-4, length: 0.01}
solver: {end_time: 0.01}
output: {interval: 0.001}
)";

std::filesystem::path writeModel(const std::string &name, const std::string &text) {
  // One folder per test case: CTest runs the test cases of this file in parallel.
  const auto dir =
      std::filesystem::temp_directory_path() / ("blast_gas_model_test_" + blast::test::testCaseFolder());
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::string &text, const std::vector<std::string> &overrides = {}) {
  const auto path = writeModel("bad.yaml", text);
  try {
    const auto root = io::InputNode::loadFile(path.string(), overrides);
    gas::GasRunOptions options;
    options.outputDirectory = (path.parent_path() / "out").string();
    options.quiet = true;
    (void)gas::runGasModel(root, options);
  } catch (const InputError &e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string text, const std::string &from, const std::string &to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}
} // namespace

TEST_CASE("A valid model runs and writes every history variable with units", "[gas][model]") {
  const auto path = writeModel("ok.yaml", kValid);
  gas::GasRunOptions options;
  options.outputDirectory = (path.parent_path() / "ok").string();
  options.quiet = true;
  const auto summary = gas::runGasModel(io::InputNode::loadFile(path.string()), options);
  CHECK(summary.records == 11);
  io::HistoryReader history(options.outputDirectory + "/history.nc");
  for (const auto *name :
       {"pressure", "density", "temperature", "mass", "internal_energy", "volume", "mass_flow", "mach_in",
        "mach_out", "choked", "mass_balance_error", "energy_balance_error"}) {
    INFO(name);
    CHECK(history.hasVariable(name));
    CHECK_FALSE(history.units(name).empty());
  }
  CHECK(history.labels("chamber") == std::vector<std::string>{"v", "out"});
}

TEST_CASE("Bad model files end with one located message", "[gas][model][input]") {
  // An unknown key, with its line and the allowed keys.
  const auto unknown = errorOf(replaced(kValid, "pressure: 1.0e6}", "pressure: 1.0e6, presure: 2}"));
  CHECK_THAT(unknown, Catch::Contains("bad.yaml:4") && Catch::Contains("chambers[0].presure") &&
                          Catch::Contains("unknown key"));
  // A negative volume, with the allowed range and the unit.
  const auto negative = errorOf(replaced(kValid, "volume: 0.01", "volume: -0.01"));
  CHECK_THAT(negative, Catch::Contains("bad.yaml:4") && Catch::Contains("chambers[0].volume") &&
                           Catch::Contains("(0, inf)") && Catch::Contains("m^3"));
  // A conduit to a chamber that does not exist.
  const auto dangling = errorOf(replaced(kValid, "to: out", "to: nowhere"));
  CHECK_THAT(dangling, Catch::Contains("conduits[0].to") && Catch::Contains("no chamber named 'nowhere'"));
  // A wrong type.
  const auto type = errorOf(replaced(kValid, "end_time: 0.01", "end_time: soon"));
  CHECK_THAT(type, Catch::Contains("solver.end_time") && Catch::Contains("not a number"));
  // A missing required key.
  const auto missing = errorOf(replaced(kValid, "solver: {end_time: 0.01}", "solver: {max_step: 0.01}"));
  CHECK_THAT(missing, Catch::Contains("solver.end_time") && Catch::Contains("required"));
  // An EOS outside its range.
  const auto eos = errorOf(replaced(kValid, "gamma: 1.4", "gamma: 0.9"));
  CHECK_THAT(eos, Catch::Contains("eos.gamma") && Catch::Contains("(1, 3]"));
  // An unknown flow mode, and an override of a path that does not exist.
  CHECK_THAT(errorOf(std::string(kValid) + "flow_mode: fast\n"), Catch::Contains("consistent, paper"));
  CHECK_THAT(errorOf(kValid, {"conduits.n.frictin=1"}), Catch::Contains("conduits.n.frictin"));
  // The Newton iterations per stage: a whole number in [1, 50].
  CHECK_THAT(errorOf(kValid, {"solver.max_newton_iterations=0"}),
             Catch::Contains("solver.max_newton_iterations") && Catch::Contains("[1, 50]"));
  CHECK_THAT(errorOf(kValid, {"solver.max_newton_iterations=2.5"}), Catch::Contains("whole number"));
  CHECK_THAT(errorOf(kValid, {"solver.newton_predictor=guess"}),
             Catch::Contains("solver.newton_predictor") && Catch::Contains("previous, extrapolated"));
}

TEST_CASE("Charges need exactly one of specific energy, temperature and pressure", "[gas][model][input]") {
  const std::string base = std::string(kValid) + "charges:\n  - {chamber: v, mass: 0.1";
  CHECK_THAT(errorOf(base + "}\n"), Catch::Contains("exactly one of"));
  CHECK_THAT(errorOf(base + ", specific_energy: 1e6, temperature: 3000}\n"),
             Catch::Contains("exactly one of"));
  CHECK_THAT(errorOf(base + ", density: 1600, pressure: 1e9, temperature: 3000}\n"),
             Catch::Contains("exactly one of"));
  CHECK(errorOf(base + ", specific_energy: 1e6}\n").empty());
  CHECK(errorOf(base + ", density: 1600, pressure: 1e9}\n").empty());
  CHECK(errorOf(base + ", density: 1600, temperature: 3000}\n").empty());
}

TEST_CASE("A charge's pressure needs its density, and the explosive must fit in its chamber",
          "[gas][model][input][charge]") {
  const std::string base = std::string(kValid) + "charges:\n  - {chamber: v, mass: 0.1";
  CHECK_THAT(errorOf(base + ", pressure: 1e9}\n"),
             Catch::Contains("charges[0].pressure") && Catch::Contains("density"));
  // 0.1 kg at 5 kg/m^3 is 0.02 m^3 in a chamber of 0.01 m^3: the density must exceed 10 kg/m^3.
  CHECK_THAT(errorOf(base + ", density: 5.0, specific_energy: 1e6}\n"),
             Catch::Contains("charges[0].density") && Catch::Contains("> 10"));
  CHECK_THAT(errorOf(base + ", density: -1, specific_energy: 1e6}\n"),
             Catch::Contains("charges[0].density") && Catch::Contains("(0, inf)"));
  CHECK_THAT(errorOf(std::string(kValid) + "charges:\n  - {chamber: out, mass: 0.1, specific_energy: 1e6}\n"),
             Catch::Contains("charges[0].chamber") && Catch::Contains("non-reservoir"));
}

TEST_CASE("A conduit can open when a named charge has detonated", "[gas][model][charge]") {
  const std::string model =
      replaced(kValid, "length: 0.01}", "length: 0.01, opens_on: main_detonated}") +
      "charges:\n  - {name: main, chamber: v, mass: 0.001, density: 1000, specific_energy: 1e6,\n"
      "     column: {length: 0.1, velocity: 1000, cells: 10}}\n";
  CHECK(errorOf(model).empty());
  CHECK_THAT(errorOf(replaced(model, "name: main,", "name: other,")),
             Catch::Contains("conduits[0].opens_on") && Catch::Contains("<charge name>_detonated"));
  CHECK_THAT(errorOf(replaced(model, "charges:\n",
                              "charges:\n  - {name: main, chamber: v, mass: 0.001, "
                              "specific_energy: 1e6}\n")),
             Catch::Contains("charges[1].name") && Catch::Contains("used twice"));
}

TEST_CASE("Named EOS sets are found beside the model and in models/eos", "[gas][model][eos]") {
  const std::string source = std::getenv("BLAST_SOURCE_DIR") ? std::getenv("BLAST_SOURCE_DIR") : ".";
  const auto path = std::filesystem::path(source) / "models" / "example2-projectile.yaml";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string model = text.str();
  const auto begin = model.find("eos:");
  const auto end = model.find("flow_mode:");
  model.replace(begin, end - begin, "eos: {set: nitroglycerin}\n");
  const auto written = writeModel("set.yaml", model);
  // The temp folder has no eos/ folder: the search falls back to the source models/eos.
  const auto root = io::InputNode::loadFile(written.string());
  const gas::GasModel loaded = gas::loadGasModel(root, gas::EosRegistry::withBuiltins());
  CHECK(loaded.eos->name() == "density-power");
  CHECK(loaded.eos->gamma() == 1.15);
  CHECK_THAT(errorOf(replaced(kValid, "eos: {model: ideal-gas, gamma: 1.4, gas_constant: 287.0}",
                              "eos: {set: unobtainium}")),
             Catch::Contains("no EOS set 'unobtainium'"));
}

TEST_CASE("A run whose time step collapses ends at once with the reason", "[gas][model]") {
  // models/vessel-blowdown.yaml with a vessel of 1e-12 m^3: it empties into the near vacuum
  // within 1e-10 s, after which the steps stay near 2e-13 s and the 2 ms record interval would take
  // ~2e9 steps. The run used to go silent for minutes; it must end within a few chunks of steps,
  // naming step and time.
  const auto path = writeModel("collapse.yaml", R"(title: collapse
eos: {model: ideal-gas, gamma: 1.4, gas_constant: 287.0}
chambers:
  - {name: v, volume: 1.0e-12, pressure: 1.0e6}
  - {name: out, reservoir: true, pressure: 100.0}
conduits:
  - {name: n, from: v, to: out, inlet_area: 1.0e-4, length: 0.01}
solver: {end_time: 0.2, relative_tolerance: 1.0e-9, absolute_tolerance: 1.0e-12}
output: {interval: 0.002}
)");
  gas::GasRunOptions options;
  options.outputDirectory = (path.parent_path() / "collapse").string();
  options.quiet = true;
  const auto root = io::InputNode::loadFile(path.string());
  CHECK_THROWS_WITH(gas::runGasModel(root, options),
                    Catch::Contains("the time step collapsed to") && Catch::Contains("more steps"));
}
