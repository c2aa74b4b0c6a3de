#include "blast/io/OutputGrid.h"

#include <algorithm>
#include <cmath>

namespace blast::io {

OutputGrid::OutputGrid(double start, double endTime, double recordInterval, double snapshotInterval)
    : start_(start), end_(endTime), recordInterval_(recordInterval), snapshotInterval_(snapshotInterval) {
  const double k = std::round((endTime - start) / recordInterval);
  const double grid = start + k * recordInterval;
  if (std::abs(grid - endTime) <= 1e-9 * recordInterval) {
    end_ = grid;
  }
}

void OutputGrid::resume(long nextRecord, long nextSnapshot) {
  nextRecord_ = nextRecord;
  nextSnapshot_ = nextSnapshot;
}

double OutputGrid::at(long k, double interval) const {
  // A grid point within round-off past the end is the end (a snapshot there is the end's).
  const double grid = start_ + static_cast<double>(k) * interval;
  return grid <= end_ + 1e-9 * interval ? std::min(grid, end_) : end_;
}

bool OutputGrid::onGrid(long k, double interval) const {
  return start_ + static_cast<double>(k) * interval <= end_ + 1e-9 * interval;
}

double OutputGrid::target() const {
  return std::min(at(nextRecord_, recordInterval_), at(nextSnapshot_, snapshotInterval_));
}

bool OutputGrid::recordDue(double t) const {
  return t >= at(nextRecord_, recordInterval_) * (1.0 - 1e-12);
}

bool OutputGrid::snapshotDue(double t) const {
  return t >= at(nextSnapshot_, snapshotInterval_) * (1.0 - 1e-12);
}

bool OutputGrid::recordIsLast() const {
  return start_ + static_cast<double>(nextRecord_) * recordInterval_ >= end_ - 1e-9 * recordInterval_;
}

void OutputGrid::advanceRecord() {
  nextRecord_ += onGrid(nextRecord_, recordInterval_) ? 1 : 0;
}

void OutputGrid::advanceSnapshot() {
  nextSnapshot_ += onGrid(nextSnapshot_, snapshotInterval_) ? 1 : 0;
}

bool OutputGrid::finished(double t) const {
  return t >= end_ * (1.0 - 1e-12);
}

} // namespace blast::io
