#pragma once
// One run per output folder. A run holds DIR/.blastfdem.lock (its PID) from start to end: a second
// run into the same folder is refused, naming the holder, instead of mixing its records and
// snapshots with the first's. A lock left by a run that was killed is found stale (no such
// process) and taken over.
#include <filesystem>
#include <string>

namespace blast::io {

class OutputLock {
public:
  // Creates the folder if needed and takes its lock; throws InputError (bad usage, exit 2) when a
  // live process holds it.
  explicit OutputLock(const std::filesystem::path &directory);
  ~OutputLock();
  OutputLock(const OutputLock &) = delete;
  OutputLock &operator=(const OutputLock &) = delete;
  OutputLock(OutputLock &&) = delete;
  OutputLock &operator=(OutputLock &&) = delete;

  [[nodiscard]] const std::filesystem::path &path() const { return path_; }
  // True when the lock was taken over from a run that no longer exists.
  [[nodiscard]] bool tookOverStale() const { return stale_; }

private:
  std::filesystem::path path_;
  bool stale_ = false;
};

// Removes what an earlier run wrote into `directory` (history.nc, restart.nc, mesh.pvd and the mesh/
// snapshots named solid_N.vtu and cracks_N.vtu), so that a new run's files are not mixed with stale ones.
// Other files are left alone. Call it while holding the folder's OutputLock.
void clearRunOutputs(const std::filesystem::path &directory);

} // namespace blast::io
