#include "blast/gas/GasRun.h"

#include "blast/core/Progress.h"
#include "blast/gas/GasCheckpoint.h"
#include "blast/gas/GasHistory.h"
#include "blast/gas/GasModel.h"
#include "blast/io/OutputLock.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

namespace blast::gas {

GasRunSummary runGasModel(const io::InputNode &root, const GasRunOptions &options) {
  const auto wallStart = std::chrono::steady_clock::now();
  GasModel model = loadGasModel(root, EosRegistry::withBuiltins());
  for (const auto &node : root.list("chambers")) {
    if (node.has("volume_from")) {
      node.fail("volume_from", "a gas network alone has no solid to take a volume from: only a coupled model "
                               "(with `solid` and `coupling`) does; give the chamber a `volume`");
    }
  }
  root.checkUnknownKeys();
  if (options.checkOnly) {
    return {};
  }

  const std::filesystem::path out = options.outputDirectory;
  std::filesystem::create_directories(out);
  const double start = model.integrator.startTime;
  std::unique_ptr<NetworkIntegrator> resumed;
  std::optional<io::OpenedRestart> restart;
  std::optional<io::PreviousHistory> previous;
  if (!options.checkpoint.restartFrom.empty()) {
    restart = io::openRestart(options.checkpoint.restartFrom, "gas", root, model.outputInterval, 0.0,
                              model.endTime);
    resumed = resumeGasState(*restart->reader, "gas", *model.network, model.integrator);
    if (options.checkpoint.clearOutputs) {
      io::clearRunOutputs(out); // the restart file fits: what an earlier run left here goes
    }
    previous.emplace(options.checkpoint.restartFrom, out);
  } else {
    resumed = std::make_unique<NetworkIntegrator>(*model.network, model.integrator);
  }
  NetworkIntegrator &integrator = *resumed;
  io::HistoryWriter writer((out / "history.nc").string());
  writer.addGlobalAttribute("title", model.title);
  writer.addGlobalAttribute("source", "blastfdem gas network");
  GasHistory history(writer, *model.network);
  writer.endDefinition();
  io::CheckpointSchedule checkpoints(options.checkpoint, out);
  // A run that writes restart files, or continues one, starts the method afresh after each record
  // (NetworkIntegrator::restartMethod), so that a restart file written there continues as this run
  // does; other runs keep the method's history (a Jacobian and a KLU analysis less per record).
  const bool resumable = checkpoints.enabled() || restart.has_value();
  const auto record = [&](long index, bool last) {
    writer.beginRecord(integrator.time());
    history.write(integrator.time(), integrator.state());
    writer.flush();
    if (resumable) {
      integrator.restartMethod();
    }
    if (checkpoints.due(last)) {
      io::RestartWriter entries;
      saveGasState(entries, "gas", *model.network, integrator);
      entries.putInteger("gas.next_record", index + 1);
      checkpoints.write(entries, "gas", root,
                        {integrator.time(), writer.records(), 0, model.outputInterval, 0.0});
    }
  };
  Progress progress("gas", model.integrator.startTime, model.endTime, options.quiet ? nullptr : stderr);
  // Also between records: a run whose steps are small reports where it is.
  integrator.setProgressObserver([&progress](double t, long steps) { progress.update(t, steps); });
  const auto records = static_cast<long>(std::ceil((model.endTime - start) / model.outputInterval - 1e-9));
  long first = 1;
  if (restart) {
    writer.copyRecords(previous->path(), restart->position.records);
    previous->copied();
    first = static_cast<long>(restart->reader->integer("gas.next_record"));
    const auto written = static_cast<long>(restart->position.records);
    if ((first != written && first != written - 1) || integrator.time() != restart->position.time) {
      restart->reader->fail("gas.next_record", "does not fit the records written (" +
                                                   std::to_string(written) +
                                                   ") or the checkpoint's time (a damaged file)");
    }
    if (integrator.time() >= model.endTime * (1.0 - 1e-12)) {
      first = records + 1; // checkpointed at the end: nothing left to run
    }
  } else {
    record(0, records == 0);
  }
  std::chrono::steady_clock::duration integrating{};
  for (long k = first; k <= records; ++k) {
    // Records on the grid start + k interval; an end time within round-off of the grid counts as on
    // it (so that a run to T/2 stops where a run to T records). A last record before the grid is
    // the end's: a run continued past it records k again.
    const double grid = start + static_cast<double>(k) * model.outputInterval;
    const bool onGrid = grid <= model.endTime + 1e-9 * model.outputInterval;
    const double target = onGrid ? grid : model.endTime;
    const auto stepStart = std::chrono::steady_clock::now();
    integrator.advanceTo(target);
    integrating += std::chrono::steady_clock::now() - stepStart;
    record(onGrid ? k : k - 1, k == records);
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
    std::printf("  history: %s (%zu records)\n", (out / "history.nc").string().c_str(), summary.records);
    if (checkpoints.enabled()) {
      std::printf("  restart file: %s\n", checkpoints.path().string().c_str());
    }
  }
  return summary;
}

} // namespace blast::gas
