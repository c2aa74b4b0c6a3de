#pragma once
// `blastfdem run` of a model with a `solid:` and a `coupling:` block: runs the coupled explosion to
// solver.end_time, writes OUT/history.nc (gas, solid and coupling series) every output.interval and
// OUT/mesh/*.vtu + OUT/mesh.pvd every output.snapshot_interval, and prints the gas mass and energy
// balances, the solid's energy balance and the work across the interface.
#include "blast/io/InputNode.h"
#include "blast/io/RunCheckpoint.h"

#include <string>

namespace blast::coupling {

struct CoupledRunOptions {
  std::string outputDirectory = "out";
  bool quiet = false;               // no progress and no summary
  bool checkOnly = false;           // read, build and check the model; run nothing, write nothing
  io::CheckpointOptions checkpoint; // restart files (--checkpoint-every, --restart)
};

struct CoupledRunSummary {
  double endTime = 0.0;
  long macroSteps = 0;
  long solidSteps = 0;
  std::size_t records = 0;
  double gasMassError = 0.0;     // relative
  double gasEnergyError = 0.0;   // relative
  double solidEnergyError = 0.0; // relative
  double interfaceError = 0.0;   // |gas work - load work| / (initial gas energy + energy detonated)
  double wallSeconds = 0.0;
  double solidSeconds = 0.0, gasSeconds = 0.0, couplingSeconds = 0.0;
};

// Throws InputError for bad input, SolverError if the run fails.
CoupledRunSummary runCoupledModel(const io::InputNode &root, const CoupledRunOptions &options);

} // namespace blast::coupling
