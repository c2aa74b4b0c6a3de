#include "blast/io/OutputGrid.h"

#include "blast/io/OutputLoop.h"
#include "blast/io/RunCheckpoint.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

using blast::io::OutputGrid;

namespace {
struct Outputs {
  std::vector<double> records;
  std::vector<double> snapshots;
};

// A run that can stop anywhere (its advance reaches the target exactly), from `grid`'s state.
Outputs runOn(OutputGrid &grid, double &t) {
  Outputs out;
  bool finished = grid.finished(t) && t > 0.0;
  while (!finished) {
    t = grid.target();
    bool last = false;
    if (grid.recordDue(t)) {
      last = grid.recordIsLast();
      out.records.push_back(t);
      grid.advanceRecord();
    }
    if (grid.snapshotDue(t)) {
      out.snapshots.push_back(t);
      grid.advanceSnapshot();
    }
    finished = last;
  }
  return out;
}
} // namespace

TEST_CASE("output grid: records and snapshots on start + k interval, and at the end", "[io][output]") {
  OutputGrid grid(0.0, 1.0, 0.3, 0.25);
  double t = 0.0;
  const Outputs out = runOn(grid, t);
  // Exactly k x interval (no sum drifts), then the end: 0.9 + 0.3 is past 1.
  REQUIRE(out.records.size() == 4);
  CHECK(out.records[0] == 0.3);
  CHECK(out.records[1] == 2 * 0.3);
  CHECK(out.records[2] == 3 * 0.3);
  CHECK(out.records[3] == 1.0);
  CHECK(out.snapshots == std::vector<double>{0.25, 0.5, 0.75, 1.0});
  CHECK(t == 1.0);
}

TEST_CASE("output grid: an end within round-off of a grid point is that point", "[io][output]") {
  // 3 x 0.3 is 0.8999999999999999 in doubles, not 0.9: the end moves onto the grid and ends there.
  REQUIRE(3 * 0.3 != 0.9);
  OutputGrid grid(0.0, 0.9, 0.3, 0.45);
  CHECK(grid.endTime() == 3 * 0.3);
  double t = 0.0;
  const Outputs out = runOn(grid, t);
  CHECK(out.records == std::vector<double>{0.3, 2 * 0.3, 3 * 0.3});
  CHECK(out.snapshots.back() == 3 * 0.3);
  // An end 1e-3 of an interval off the grid is its own point.
  OutputGrid off(0.0, 1.0003, 0.1, 0.5);
  CHECK(off.endTime() == 1.0003);
  // A snapshot grid point within round-off past the end is the end's snapshot.
  OutputGrid snap(0.0, 1.0, 0.25, 0.333333333334);
  double s = 0.0;
  const Outputs last = runOn(snap, s);
  REQUIRE(last.snapshots.size() == 3);
  CHECK(last.snapshots.back() == 1.0);
}

TEST_CASE("output grid: a run to T/2 continued to T takes the outputs of a run to T", "[io][output]") {
  OutputGrid whole(0.0, 1.0, 0.125, 0.25);
  double tWhole = 0.0;
  const Outputs all = runOn(whole, tWhole);

  OutputGrid half(0.0, 0.55, 0.125, 0.25); // ends off the grid: its last record is the end's
  double t = 0.0;
  const Outputs first = runOn(half, t);
  CHECK(first.records.back() == 0.55);
  OutputGrid rest(0.0, 1.0, 0.125, 0.25);
  rest.resume(half.nextRecord(), half.nextSnapshot());
  const Outputs second = runOn(rest, t);
  // The grid point after the early end (0.625) is still taken, then the run goes on as the whole.
  std::vector<double> records(first.records.begin(), first.records.end() - 1);
  records.insert(records.end(), second.records.begin(), second.records.end());
  CHECK(records == all.records);
  CHECK(second.snapshots.back() == 1.0);
}

namespace {
// A run whose advances stop short of the target (steps of 0.07 s), logging what the loop asks for.
struct LoggedRun {
  double t = 0.0;
  std::vector<std::string> log;
  blast::io::RunSteps steps() {
    blast::io::RunSteps s;
    s.time = [this] { return t; };
    s.advance = [this](double target) { t = std::min(target, t + 0.07); };
    s.record = [this] { log.push_back("record " + std::to_string(t)); };
    s.snapshot = [this] { log.push_back("snapshot " + std::to_string(t)); };
    s.checkpoint = [this] { log.push_back("checkpoint " + std::to_string(t)); };
    return s;
  }
};
} // namespace

TEST_CASE("output loop: start, grid points reached through short advances, end", "[io][output]") {
  OutputGrid grid(0.0, 0.5, 0.2, 0.25);
  LoggedRun run;
  const blast::io::CheckpointSchedule none({}, ".");
  blast::io::runOutputLoop(grid, none, false, run.steps());
  const std::vector<std::string> expected{"record 0.000000",   "snapshot 0.000000", "record 0.200000",
                                          "snapshot 0.250000", "record 0.400000",   "record 0.500000",
                                          "snapshot 0.500000"};
  CHECK(run.log == expected);
}

TEST_CASE("output loop: restart files after every record and its snapshot, none before the start's",
          "[io][output]") {
  OutputGrid grid(0.0, 0.4, 0.2, 0.2);
  LoggedRun run;
  blast::io::CheckpointOptions every;
  every.every = 0.0; // after every record
  const blast::io::CheckpointSchedule schedule(every, ".");
  blast::io::runOutputLoop(grid, schedule, false, run.steps());
  const std::vector<std::string> expected{"record 0.000000", "snapshot 0.000000", "checkpoint 0.000000",
                                          "record 0.200000", "snapshot 0.200000", "checkpoint 0.200000",
                                          "record 0.400000", "snapshot 0.400000", "checkpoint 0.400000"};
  CHECK(run.log == expected);

  // Continued from the restart file written at 0.2 s: no second record of its start.
  OutputGrid resumed(0.0, 0.4, 0.2, 0.2); // the grid of the model's start, as a run builds it
  resumed.resume(2, 2);                   // the counters that restart file kept
  LoggedRun rest;
  rest.t = 0.2;
  blast::io::runOutputLoop(resumed, schedule, true, rest.steps());
  const std::vector<std::string> tail{"record 0.400000", "snapshot 0.400000", "checkpoint 0.400000"};
  CHECK(rest.log == tail);
}
