#include "blast/io/RunCheckpoint.h"

#include "blast/core/Error.h"
#include "blast/core/NumberText.h"

#include <sstream>
#include <system_error>
#include <utility>
#include <vector>

namespace blast::io {
namespace {
constexpr const char *kChangeableKey = "solver.end_time";

// Every key the readers took, with its value and default, one per line; end_time left out.
std::string modelKeys(const InputNode &root) {
  std::string text;
  for (const auto &key : root.keysRead()) {
    if (key.path != kChangeableKey) {
      text += key.path + "\t" + key.value + "\t" + key.fallback + "\n";
    }
  }
  return text;
}

std::vector<std::vector<std::string>> keyLines(const std::string &text) {
  std::vector<std::vector<std::string>> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::string field;
    std::istringstream split(line);
    while (std::getline(split, field, '\t')) {
      fields.push_back(field);
    }
    fields.resize(3);
    lines.push_back(fields);
  }
  return lines;
}

std::string shown(const std::vector<std::string> &key) {
  return key[1].empty() ? "its default " + key[2] : key[1];
}

// The first key that differs between the checkpointed model and this one, as a sentence.
std::string firstDifference(const std::string &saved, const std::string &now) {
  const auto before = keyLines(saved);
  const auto after = keyLines(now);
  for (const auto &key : after) {
    bool found = false;
    for (const auto &old : before) {
      if (old[0] == key[0]) {
        found = true;
        if (shown(old) != shown(key)) {
          return "'" + key[0] + "' is " + shown(key) + ", the checkpointed run had " + shown(old);
        }
      }
    }
    if (!found) {
      return "'" + key[0] + "' is read now but was not in the checkpointed run";
    }
  }
  for (const auto &old : before) {
    bool found = false;
    for (const auto &key : after) {
      found = found || key[0] == old[0];
    }
    if (!found) {
      return "'" + old[0] + "' was in the checkpointed run but is not in this model";
    }
  }
  return "";
}
} // namespace

CheckpointSchedule::CheckpointSchedule(const CheckpointOptions &options,
                                       std::filesystem::path outputDirectory)
    : options_(options), outputDirectory_(std::move(outputDirectory)),
      last_(std::chrono::steady_clock::now()) {}

bool CheckpointSchedule::due(bool lastRecord) const {
  if (!enabled()) {
    return false;
  }
  return lastRecord ||
         std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count() >= options_.every;
}

void CheckpointSchedule::write(RestartWriter &entries, const std::string &kind, const InputNode &root,
                               const RecordPosition &position) {
  entries.putText("run.kind", kind);
  entries.putText("run.model", root.file());
  entries.putText("run.keys", modelKeys(root));
  entries.put("run.time", position.time);
  entries.putInteger("run.records", static_cast<std::int64_t>(position.records));
  entries.putInteger("run.snapshots", static_cast<std::int64_t>(position.snapshots));
  entries.put("run.record_interval", position.recordInterval);
  entries.put("run.snapshot_interval", position.snapshotInterval);
  entries.commit(path().string());
  last_ = std::chrono::steady_clock::now();
}

OpenedRestart openRestart(const std::filesystem::path &file, const std::string &kind, const InputNode &root,
                          double recordInterval, double snapshotInterval, double endTime) {
  OpenedRestart opened;
  opened.reader = std::make_unique<RestartReader>(file.string());
  const RestartReader &r = *opened.reader;
  const std::string prefix = "--restart " + file.string() + ": ";
  if (!r.has("run.kind")) {
    throw InputError(prefix + "not a blastfdem restart file (it has no run.kind)");
  }
  if (r.text("run.kind") != kind) {
    throw InputError(prefix + "a restart file of a " + r.text("run.kind") + " run, this model is a " + kind +
                     " model");
  }
  const std::string difference = firstDifference(r.text("run.keys"), modelKeys(root));
  if (!difference.empty()) {
    throw InputError(prefix + "the model differs from the checkpointed one (" + r.text("run.model") +
                     "): " + difference + ". Only " + kChangeableKey + " may change on restart");
  }
  auto &p = opened.position;
  p.time = r.real("run.time");
  p.records = static_cast<std::size_t>(r.integer("run.records"));
  p.snapshots = static_cast<std::size_t>(r.integer("run.snapshots"));
  p.recordInterval = r.real("run.record_interval");
  p.snapshotInterval = r.real("run.snapshot_interval");
  if (p.recordInterval != recordInterval || p.snapshotInterval != snapshotInterval) {
    throw InputError(prefix + "records every " + numberText(recordInterval) + " s and snapshots every " +
                     numberText(snapshotInterval) + " s, the checkpointed run " +
                     numberText(p.recordInterval) + " and " + numberText(p.snapshotInterval) +
                     " s (a default interval follows solver.end_time: write output.interval and "
                     "output.snapshot_interval into the model to restart with another end time)");
  }
  if (p.time > endTime * (1.0 + 1e-12)) {
    throw InputError(prefix + "the checkpoint is at t = " + numberText(p.time) +
                     " s, past solver.end_time = " + numberText(endTime) +
                     " s: a restart continues a run, it cannot shorten it");
  }
  return opened;
}

PreviousHistory::PreviousHistory(const std::filesystem::path &restartFile,
                                 const std::filesystem::path &outputDirectory) {
  const auto folder =
      restartFile.parent_path().empty() ? std::filesystem::path(".") : restartFile.parent_path();
  const auto source = folder / "history.nc";
  // A restart in place that was killed before it had copied the records left the history it
  // continues moved aside: that one is still the history of the restart file.
  const auto aside = folder / "history.nc.before-restart";
  std::error_code error;
  const bool inPlace = std::filesystem::equivalent(folder, outputDirectory, error);
  path_ = source;
  if (inPlace && std::filesystem::exists(aside, error)) {
    original_ = source;
    path_ = aside;
    movedAside_ = true;
    return;
  }
  if (!std::filesystem::exists(source, error)) {
    throw InputError("--restart " + restartFile.string() + ": no history.nc beside it to continue");
  }
  if (inPlace) {
    original_ = source;
    path_ = aside;
    std::filesystem::rename(source, path_);
    movedAside_ = true;
  }
}

void PreviousHistory::copied() {
  if (movedAside_) {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
    movedAside_ = false;
  }
}

PreviousHistory::~PreviousHistory() {
  if (movedAside_) {
    std::error_code ignored;
    std::filesystem::rename(path_, original_, ignored);
  }
}

} // namespace blast::io
