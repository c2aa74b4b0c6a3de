#pragma once
// The loop of a run that records a history and writes snapshots (solid and coupled runs): advance
// to the output grid's next time, take the record due there and then the snapshot due there, and
// after a record the restart file when the checkpoint schedule asks for one (always after the
// end's record). A new run first records, snapshots and checkpoints its start; a run continued
// from a restart file took those before it stopped.
#include "blast/io/OutputGrid.h"
#include "blast/io/RunCheckpoint.h"

#include <functional>

namespace blast::io {

struct RunSteps {
  std::function<double()> time;               // where the run stands, s
  std::function<void(double target)> advance; // one advance toward target; it may stop short
  std::function<void()> record;
  std::function<void()> snapshot;
  std::function<void()> checkpoint; // writes the restart file
};

// Runs `steps` until the grid's end is recorded. `resumed`: continued from a restart file (the
// grid resumed from its counters).
void runOutputLoop(OutputGrid &grid, const CheckpointSchedule &checkpoints, bool resumed,
                   const RunSteps &steps);

} // namespace blast::io
