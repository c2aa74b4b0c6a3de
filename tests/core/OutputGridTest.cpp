#include "blast/io/OutputGrid.h"

#include <catch2/catch.hpp>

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
