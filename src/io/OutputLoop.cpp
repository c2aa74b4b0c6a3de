#include "blast/io/OutputLoop.h"

namespace blast::io {

void runOutputLoop(OutputGrid &grid, const CheckpointSchedule &checkpoints, bool resumed,
                   const RunSteps &steps) {
  if (!resumed) {
    steps.record();
    steps.snapshot();
    if (checkpoints.due(false)) {
      steps.checkpoint();
    }
  }
  bool finished = resumed && grid.finished(steps.time());
  while (!finished) {
    const double target = grid.target();
    // A run that stops within round-off short of a grid point has reached it.
    while (steps.time() < target * (1.0 - 1e-12)) {
      steps.advance(target);
    }
    bool recorded = false;
    bool last = false;
    if (grid.recordDue(steps.time())) {
      last = grid.recordIsLast();
      steps.record();
      recorded = true;
      grid.advanceRecord();
    }
    if (grid.snapshotDue(steps.time())) {
      steps.snapshot();
      grid.advanceSnapshot();
    }
    if (recorded && checkpoints.due(last)) {
      steps.checkpoint();
    }
    finished = last;
  }
}

} // namespace blast::io
