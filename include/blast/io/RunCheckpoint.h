#pragma once
// Checkpoints of a run (`blastfdem run --checkpoint-every SECONDS`, `--restart FILE`): the parts
// every kind of run (gas, solid, coupled) shares. A run writes OUT/restart.nc after a record, once
// SECONDS of wall time have passed since the last one, and after its last record; a run started
// with --restart reads the model the same way, checks it is the one checkpointed, restores the
// state and continues the records from there.
//
// What may change on restart: solver.end_time, and nothing else. Every other key the model's
// readers took is compared with the checkpointed run's (value by value, --set included), and a
// difference is refused naming the key: anything else would continue another model.
#include "blast/io/InputNode.h"
#include "blast/io/RestartFile.h"

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace blast::io {

struct CheckpointOptions {
  double every = -1.0;               // s of wall time between restart files; 0: every record; < 0: none
  std::filesystem::path restartFrom; // empty: a new run
  // A restart into another folder than its restart file's: what an earlier run left there is
  // removed once the restart file has been checked (io::clearRunOutputs), not before.
  bool clearOutputs = false;
};

// Where a run's records stand at a checkpoint.
struct RecordPosition {
  double time = 0.0;             // s, simulated
  std::size_t records = 0;       // history records written so far
  std::size_t snapshots = 0;     // mesh snapshots written so far (solid and coupled runs)
  double recordInterval = 0.0;   // s
  double snapshotInterval = 0.0; // s (0: none)
};

// Decides when a run writes its restart file and writes the common header.
class CheckpointSchedule {
public:
  CheckpointSchedule(const CheckpointOptions &options, std::filesystem::path outputDirectory);
  [[nodiscard]] bool enabled() const { return options_.every >= 0.0; }
  // After a record: true when a restart file is due (always at the last record).
  [[nodiscard]] bool due(bool lastRecord) const;
  // Writes the header (model kind, its keys, the record position) and the run's own entries
  // (already put into `entries`), atomically; restarts the wall clock.
  void write(RestartWriter &entries, const std::string &kind, const InputNode &root,
             const RecordPosition &position);
  [[nodiscard]] std::filesystem::path path() const { return outputDirectory_ / "restart.nc"; }

private:
  CheckpointOptions options_;
  std::filesystem::path outputDirectory_;
  std::chrono::steady_clock::time_point last_;
};

// Opens a restart file for a run of `kind` ("gas", "solid", "coupled") of the model read into
// `root` (after its readers ran): refuses (InputError, exit 2) a file of another kind or model,
// record intervals that differ, or a checkpoint past `endTime`, naming what differs. Returns the
// reader and the position.
struct OpenedRestart {
  std::unique_ptr<RestartReader> reader;
  RecordPosition position;
};
[[nodiscard]] OpenedRestart openRestart(const std::filesystem::path &file, const std::string &kind,
                                        const InputNode &root, double recordInterval, double snapshotInterval,
                                        double endTime);

// The history a restarted run continues is the one beside its restart file; when the run writes
// into that same folder it is moved aside first (this object), and removed once its records are
// copied (copied()). A run that fails before puts it back.
class PreviousHistory {
public:
  PreviousHistory(const std::filesystem::path &restartFile, const std::filesystem::path &outputDirectory);
  ~PreviousHistory();
  PreviousHistory(const PreviousHistory &) = delete;
  PreviousHistory &operator=(const PreviousHistory &) = delete;
  [[nodiscard]] std::string path() const { return path_.string(); }
  void copied();

private:
  std::filesystem::path path_;
  std::filesystem::path original_;
  bool movedAside_ = false;
};

} // namespace blast::io
