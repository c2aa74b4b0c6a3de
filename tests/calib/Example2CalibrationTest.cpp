// The paper's Example 2 calibration as shipped in validation/calibration/example2: one
// parameter, three charges, maximum kinetic energy of the bullet against Table 2.
#include "MockEvaluator.h"
#include "blast/calib/Calibration.h"
#include "blast/calib/SubprocessEvaluator.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace blast::calib;

namespace {
std::string sourceDir() {
  const char *dir = std::getenv("BLAST_SOURCE_DIR");
  return dir != nullptr ? dir : BLAST_SOURCE_DIR_FALLBACK;
}

// Largest |fitted - reference| / reference over the cases of the (only) scalar target.
double worstRelativeMisfit(const std::string &file, double &fitted) {
  const auto spec = CalibrationSpec::load(sourceDir() + "/validation/calibration/example2/" + file);
  test::TempDir scratch;
  SubprocessEvaluator evaluator(BLASTFDEM_EXECUTABLE, spec.modelPath, scratch.path().string());
  Calibration calibration(spec, evaluator, nullptr);
  const auto result = calibration.run();
  REQUIRE(result.best.ok);
  fitted = result.best.parameters.at(0);
  const auto &scalar = calibration.objective().scalars().at(0);
  double worst = 0.0;
  for (std::size_t c = 0; c < scalar.cases().size(); ++c) {
    const double model = scalar.measure(result.best.runs.at(calibration.objective().caseRun(0, c)));
    const double reference = scalar.cases()[c].value;
    worst = std::max(worst, std::fabs(model - reference) / reference);
    std::printf("example 2 (%s): %s: model %.1f J, Table 2 %.1f J\n", file.c_str(),
                scalar.cases()[c].name.c_str(), model, reference);
  }
  std::printf("example 2 (%s): fitted %s = %.6g, worst misfit %.2f %%, %zu evaluations in %.1f s\n",
              file.c_str(), spec.parameters[0].path.c_str(), fitted, 100.0 * worst, result.history.size(),
              result.seconds);
  return worst;
}
} // namespace

TEST_CASE("slow: Example 2, the explosion-state energy at gamma 1.15 fits Table 2's kinetic energies",
          "[calib][example2]") {
  double energy = 0.0;
  const double worst = worstRelativeMisfit("example2-energy.yaml", energy);
  // One parameter for three charges cannot be exact; the misfit left is ~1 % (at 5 g). 2 %
  // keeps a margin for model refinements and is well below the ~10 % of u_exp = Q_exp.
  CHECK(worst < 0.02);
  // Between Table 1's two candidate energies: Q_exp = 6.28 MJ/kg (the model's, 10 % low) and
  // Cv T_exp = 8.66 MJ/kg (24 % high), which bound the fit.
  CHECK(energy > 6.28e6);
  CHECK(energy < 264.0 * 4920.0 / 0.15);
}

TEST_CASE("slow: Example 2, the effective gamma fits Table 2's kinetic energies for all three charges",
          "[calib][example2]") {
  double gamma = 0.0;
  const double worst = worstRelativeMisfit("example2-gamma.yaml", gamma);
  // As for the energy: ~1 % left at 5 g, 2 % for a margin.
  CHECK(worst < 0.02);
  // With u_exp = Q_exp held the model is 10 % low at 1.15; a larger gamma turns more of the
  // energy into work.
  CHECK(gamma > 1.15);
  CHECK(gamma < 1.6);
  // The alternative, the bullet's friction force, leaves a much larger misfit (the argument
  // in example2-gamma.yaml): a constant loss F x travel cannot fit a misfit that is
  // proportional to the charge, and the model is already below Table 2.
  double force = 0.0;
  CHECK(worstRelativeMisfit("example2-friction.yaml", force) > 5.0 * worst);
}
