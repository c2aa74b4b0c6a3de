#include "blast/gas/GasRun.h"

#include "blast/core/Progress.h"
#include "blast/gas/GasHistory.h"
#include "blast/gas/GasModel.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace blast::gas {

GasRunSummary runGasModel(const io::InputNode &root, const GasRunOptions &options) {
  const auto wallStart = std::chrono::steady_clock::now();
  GasModel model = loadGasModel(root, EosRegistry::withBuiltins());
  root.checkUnknownKeys();
  if (options.checkOnly) {
    return {};
  }

  std::filesystem::create_directories(options.outputDirectory);
  NetworkIntegrator integrator(*model.network, model.integrator);
  io::HistoryWriter writer((std::filesystem::path(options.outputDirectory) / "history.nc").string());
  writer.addGlobalAttribute("title", model.title);
  writer.addGlobalAttribute("source", "blastfdem gas network");
  GasHistory history(writer, *model.network);
  writer.endDefinition();
  const auto record = [&] {
    writer.beginRecord(integrator.time());
    history.write(integrator.time(), integrator.state());
    writer.flush();
  };
  Progress progress("gas", model.integrator.startTime, model.endTime, options.quiet ? nullptr : stderr);
  // Also between records: a run whose steps are small reports where it is.
  integrator.setProgressObserver([&progress](double t, long steps) { progress.update(t, steps); });
  record();
  const double start = integrator.time();
  const auto records = static_cast<long>(std::ceil((model.endTime - start) / model.outputInterval - 1e-9));
  std::chrono::steady_clock::duration integrating{};
  for (long k = 1; k <= records; ++k) {
    const double target = std::min(model.endTime, start + static_cast<double>(k) * model.outputInterval);
    const auto stepStart = std::chrono::steady_clock::now();
    integrator.advanceTo(target);
    integrating += std::chrono::steady_clock::now() - stepStart;
    record();
    progress.update(integrator.time(), integrator.statistics().steps);
  }
  progress.finish(integrator.time(), integrator.statistics().steps);

  GasRunSummary summary;
  summary.endTime = integrator.time();
  summary.records = writer.records();
  summary.balance = model.network->balance(integrator.time(), integrator.state());
  summary.statistics = integrator.statistics();
  summary.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  summary.integrationSeconds = std::chrono::duration<double>(integrating).count();
  if (!options.quiet) {
    const auto &b = summary.balance;
    const auto &s = summary.statistics;
    std::printf("%s\n", model.title.c_str());
    std::printf("  run to t = %.6g s: %ld steps (%ld failed), %ld Newton iterations, %ld Jacobians, "
                "%ld restarts at events, %.2f s wall (%.2f s integrating)\n",
                summary.endTime, s.steps, s.failedSteps, s.newtonIterations, s.jacobianEvaluations,
                s.restarts, summary.wallSeconds, summary.integrationSeconds);
    std::printf("  mass balance:   initial %.6e + detonated %.6e - vented %.6e = %.6e kg; in gas %.6e kg; "
                "relative error %.2e\n",
                b.initialMass, b.detonatedMass, b.ventedMass, b.expectedMass(), b.gasMass, b.massError());
    std::printf("  energy balance: initial %.6e + detonated %.6e - vented %.6e - work %.6e = %.6e J; in gas "
                "%.6e J; relative error %.2e\n",
                b.initialEnergy, b.detonatedEnergy, b.ventedEnergy, b.work, b.expectedEnergy(), b.gasEnergy,
                b.energyError());
    std::printf("  history: %s (%zu records)\n",
                (std::filesystem::path(options.outputDirectory) / "history.nc").string().c_str(),
                summary.records);
  }
  return summary;
}

} // namespace blast::gas
