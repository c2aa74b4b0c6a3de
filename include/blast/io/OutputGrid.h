#pragma once
// When a run records its history and writes its snapshots: on the grids start + k interval, each
// record or snapshot where the run stands once it has reached that time. An end time within
// round-off (1e-9 of the record interval) of a record's grid point is that point, so that a run to
// T/2 stops where a run to T records. The end always gets a record and a snapshot; one there
// before its grid point is the end's, and a run continued past it still takes the grid point's.
// The counters are what a restart file keeps (resume()).
namespace blast::io {

class OutputGrid {
public:
  OutputGrid(double start, double endTime, double recordInterval, double snapshotInterval);

  // The run goes on from a restart file that saved nextRecord() and nextSnapshot().
  void resume(long nextRecord, long nextSnapshot);

  [[nodiscard]] double endTime() const { return end_; }
  // Where the run advances to next: the next record's or snapshot's time.
  [[nodiscard]] double target() const;
  // Whether the run, now at t, has reached the next record (snapshot).
  [[nodiscard]] bool recordDue(double t) const;
  [[nodiscard]] bool snapshotDue(double t) const;
  // Whether the record now due is the end's (the run stops after it).
  [[nodiscard]] bool recordIsLast() const;
  // After the record (snapshot) now due was taken.
  void advanceRecord();
  void advanceSnapshot();
  // Whether a run at t (continued from a restart file) has nothing left to do.
  [[nodiscard]] bool finished(double t) const;

  [[nodiscard]] long nextRecord() const { return nextRecord_; }
  [[nodiscard]] long nextSnapshot() const { return nextSnapshot_; }

private:
  [[nodiscard]] double at(long k, double interval) const;
  [[nodiscard]] bool onGrid(long k, double interval) const;

  double start_;
  double end_;
  double recordInterval_;
  double snapshotInterval_;
  long nextRecord_ = 1;
  long nextSnapshot_ = 1;
};

} // namespace blast::io
