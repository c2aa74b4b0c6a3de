#pragma once
// Runs a gas-network model file end to end: OUT/history.nc plus a balance summary.
#include "blast/gas/NetworkBalance.h"
#include "blast/gas/NetworkIntegrator.h"
#include "blast/io/InputNode.h"
#include "blast/io/RunCheckpoint.h"

#include <string>

namespace blast::gas {

struct GasRunOptions {
  std::string outputDirectory = "out";
  bool quiet = false;     // no progress and no summary
  bool checkOnly = false; // read, build and check the model; run nothing, write nothing
  io::CheckpointOptions checkpoint;
};

struct GasRunSummary {
  double endTime = 0.0;
  std::size_t records = 0;
  NetworkBalance balance;
  IntegratorStatistics statistics;
  double wallSeconds = 0.0;        // the whole run: reading, building, integrating, recording
  double integrationSeconds = 0.0; // inside NetworkIntegrator::advanceTo alone
};

// Reads the model (and checks it for unknown keys), runs it and writes the history.
// Throws InputError for bad input, SolverError if the run fails.
GasRunSummary runGasModel(const io::InputNode &root, const GasRunOptions &options);

} // namespace blast::gas
