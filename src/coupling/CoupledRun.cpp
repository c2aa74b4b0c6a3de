#include "blast/coupling/CoupledRun.h"

#include "blast/core/Error.h"
#include "blast/core/NumberText.h"
#include "blast/core/Progress.h"
#include "blast/coupling/CoupledHistory.h"
#include "blast/coupling/CoupledModel.h"
#include "blast/io/OutputGrid.h"
#include "blast/io/OutputLock.h"
#include "blast/io/OutputLoop.h"
#include "blast/solid/ContactModel.h"
#include "blast/solid/VtuWriter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

namespace blast::coupling {

CoupledRunSummary runCoupledModel(const io::InputNode &root, const CoupledRunOptions &options) {
  const auto wallStart = std::chrono::steady_clock::now();
  CoupledModel model = loadCoupledModel(root);
  root.checkUnknownKeys();
  if (options.checkOnly) {
    return {};
  }
  auto &sim = *model.simulation;

  const std::filesystem::path out = options.outputDirectory.empty() ? "." : options.outputDirectory;
  std::filesystem::create_directories(out);
  std::optional<io::OpenedRestart> restart;
  std::optional<io::PreviousHistory> previous;
  if (!options.checkpoint.restartFrom.empty()) {
    restart = io::openRestart(options.checkpoint.restartFrom, "coupled", root, model.outputInterval,
                              model.snapshotInterval, model.endTime);
    if (options.checkpoint.clearOutputs) {
      io::clearRunOutputs(out); // the restart file fits: what an earlier run left here goes
    }
    previous.emplace(options.checkpoint.restartFrom, out);
  }
  // Defined by the network as the model builds it (the crack chambers a run adds are not series).
  CoupledHistory history((out / "history.nc").string(), sim, model.title);
  solid::VtuWriter snapshots(out.string());
  io::CheckpointSchedule checkpoints(options.checkpoint, out);
  io::OutputGrid grid(sim.time(), model.endTime, model.outputInterval, model.snapshotInterval);
  if (restart) {
    sim.restoreState(*restart->reader, "coupled");
    grid.resume(static_cast<long>(restart->reader->integer("coupled.next_record")),
                static_cast<long>(restart->reader->integer("coupled.next_snapshot")));
  }
  Progress progress("coupled", sim.time(), model.endTime, options.quiet ? nullptr : stderr);
  const bool resumable = checkpoints.enabled() || restart.has_value();

  const auto record = [&] {
    // The solid's residual against the energy the explosion has put in so far: the solid's own
    // scale is ~0 until the first cells have pushed the wall, and a pressure that jumps at a cell
    // leaves a bounded offset of the leapfrog's full-step kinetic energy.
    const double error = history.solidEnergyError();
    if (error > 0.5) {
      // Half of the energy unaccounted for: the explicit integration has become unstable.
      throw SolverError("coupled: the solid's energy balance is violated by " + numberText(100.0 * error) +
                        " % of the energy released at t = " + numberText(sim.time()) + " s (unstable run)");
    }
    history.record();
    // A run that writes restart files, or continues one, starts the gas method afresh after each
    // record, so that a restart file written there continues as this run does.
    if (resumable) {
      sim.restartGasMethod();
    }
  };
  const auto checkpoint = [&] {
    io::RestartWriter entries;
    sim.saveState(entries, "coupled");
    entries.putInteger("coupled.next_record", grid.nextRecord());
    entries.putInteger("coupled.next_snapshot", grid.nextSnapshot());
    entries.put("coupled.snapshot_times", snapshots.times());
    checkpoints.write(entries, "coupled", root,
                      {sim.time(), history.records(), static_cast<std::size_t>(snapshots.snapshots()),
                       model.outputInterval, model.snapshotInterval});
  };
  if (restart) {
    history.continueFrom(previous->path(), restart->position.records);
    previous->copied();
    const auto times = restart->reader->reals("coupled.snapshot_times");
    restart->reader->expectCount("coupled.snapshot_times", restart->position.snapshots, times.size());
    snapshots.resume(times, options.checkpoint.restartFrom.parent_path().string());
  }
  io::RunSteps steps;
  steps.time = [&] { return sim.time(); };
  steps.advance = [&](double target) {
    (void)sim.macroStep(target);
    progress.update(sim.time(), sim.solid().steps());
  };
  steps.record = record;
  steps.snapshot = [&] { snapshots.write(sim.solid(), sim.crackFacePressures()); };
  steps.checkpoint = checkpoint;
  io::runOutputLoop(grid, checkpoints, restart.has_value(), steps);
  progress.finish(sim.time(), sim.solid().steps());

  CoupledRunSummary summary;
  summary.endTime = sim.time();
  summary.macroSteps = sim.macroSteps();
  summary.solidSteps = sim.solid().steps();
  summary.records = history.records();
  const auto gas = sim.network().balance(sim.time(), sim.gasState());
  const auto energy = sim.solid().energies();
  const auto &interface = sim.interfaceBalance();
  summary.gasMassError = gas.massError();
  summary.gasEnergyError = gas.energyError();
  summary.solidEnergyError = energy.relativeError();
  summary.interfaceError =
      std::abs(interface.mismatch()) / std::max(gas.initialEnergy + gas.detonatedEnergy, 1e-300);
  summary.solidSeconds = sim.solidSeconds();
  summary.gasSeconds = sim.gasSeconds();
  summary.couplingSeconds = sim.couplingSeconds();
  summary.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  if (!options.quiet) {
    std::printf("%s\n", model.title.c_str());
    std::printf(
        "  run to t = %.6g s: %ld macro steps, %ld solid steps, %ld gas steps; %.2f s wall (solid %.2f, "
        "gas %.2f, coupling %.2f)\n",
        summary.endTime, summary.macroSteps, summary.solidSteps, sim.integrator().statistics().steps,
        summary.wallSeconds, summary.solidSeconds, summary.gasSeconds, summary.couplingSeconds);
    const auto integration = sim.integrator().statistics();
    std::printf(
        // (ARKODE's Newton and linear-setup counters restart at each resize of a growing network.)
        "  gas network: %d chambers, %d conduits at the end (%zu real-gas flow tables); %ld failed steps, "
        "%ld Jacobians, %ld restarts, %ld resizes\n",
        sim.network().chamberCount(), sim.network().conduitCount(), sim.network().realGasTableCount(),
        integration.failedSteps, integration.jacobianEvaluations, integration.restarts, integration.resizes);
    const auto *contact = sim.solid().contact();
    std::printf("  solid: %zu failed edges, %zu eroded debris triangles (%.6e J), %zu contact searches (%zu "
                "node-face pairs kept by the last, %zu in contact)\n",
                sim.solid().failedEdgeCount(), sim.solid().erodedTriangleCount(),
                sim.solid().energies().eroded, contact != nullptr ? contact->searches() : std::size_t{0},
                contact != nullptr ? contact->candidatePairs() : std::size_t{0},
                contact != nullptr ? contact->activeContacts() : std::size_t{0});
    std::printf(
        "  gas mass balance:   initial %.6e + detonated %.6e - vented %.6e = %.6e kg; in gas %.6e kg; "
        "relative error %.2e\n",
        gas.initialMass, gas.detonatedMass, gas.ventedMass, gas.expectedMass(), gas.gasMass, gas.massError());
    std::printf(
        "  gas energy balance: initial %.6e + detonated %.6e - vented %.6e - work %.6e = %.6e J; in gas "
        "%.6e J; relative error %.2e\n",
        gas.initialEnergy, gas.detonatedEnergy, gas.ventedEnergy, gas.work, gas.expectedEnergy(),
        gas.gasEnergy, gas.energyError());
    std::printf(
        "  solid energy balance: kinetic %.6e + strain %.6e + cohesive %.6e + contact %.6e + dissipated and "
        "eroded "
        "%.6e vs work %.6e + initial %.6e J; relative error %.2e\n",
        energy.kinetic, energy.strain, energy.cohesiveStored, energy.contactStored,
        energy.fractureDissipated + energy.frictionDissipated + energy.dampingDissipated + energy.eroded,
        energy.externalWork, energy.initial, energy.relativeError());
    std::printf(
        "  interface: gas P dV work %.6e J, work of the gas loads on the solid %.6e J, held-pressure work "
        "%.6e J; mismatch %.2e of the gas energy (largest step %.3e J)\n",
        interface.gasWork, interface.loadWork, interface.heldWork, summary.interfaceError,
        interface.largestStepMismatch);
    std::printf("  history: %s (%zu records), snapshots: %s\n", (out / "history.nc").string().c_str(),
                summary.records, snapshots.pvdPath().c_str());
    if (checkpoints.enabled()) {
      std::printf("  restart file: %s\n", checkpoints.path().string().c_str());
    }
  }
  return summary;
}

} // namespace blast::coupling
