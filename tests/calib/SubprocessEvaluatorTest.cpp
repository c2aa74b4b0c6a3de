// The environment a calibration's model runs get: OMP_NUM_THREADS shares the cores among the runs
// that go at once, unless the caller set it. A stand-in executable prints what it sees and fails,
// and the failed run's message carries its last output.
#include "blast/calib/SubprocessEvaluator.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

using namespace blast::calib;
namespace fs = std::filesystem;

TEST_CASE("Model runs get OMP_NUM_THREADS to share the cores", "[calib][subprocess]") {
  const fs::path script = fs::temp_directory_path() / "blastfdem-threads-probe.sh";
  {
    std::ofstream out(script);
    out << "#!/bin/sh\necho \"probe threads=${OMP_NUM_THREADS:-unset}\"\nexit 1\n";
  }
  fs::permissions(script, fs::perms::owner_all);
  SubprocessEvaluator evaluator(script.string(), "model.yaml");
  const char *given = std::getenv("OMP_NUM_THREADS");
  evaluator.setRunThreads(3);
  const auto result = evaluator.run({}, {});
  // The caller's own setting wins.
  const std::string expected = given != nullptr ? std::string("probe threads=") + given : "probe threads=3";
  CHECK_THAT(result.message, Catch::Contains(expected));
  if (given == nullptr) {
    evaluator.setRunThreads(0); // the runs inherit the environment as it is
    CHECK_THAT(evaluator.run({}, {}).message, Catch::Contains("probe threads=unset"));
  }
  fs::remove(script);
}
