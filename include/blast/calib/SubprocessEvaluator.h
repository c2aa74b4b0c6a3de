#pragma once
// Evaluates a model by running `EXECUTABLE run MODEL -o TMPDIR --quiet --set p=v ...`
// (posix_spawn + waitpid), each run in its own temporary directory, removed afterwards.
// Reads the wanted series from TMPDIR/history.nc. A run past its time limit is killed (SIGKILL)
// and fails, so one model that hangs cannot hold a calibration.
#include "blast/calib/ModelEvaluator.h"

#include <mutex>
#include <string>

namespace blast::calib {

class SubprocessEvaluator : public ModelEvaluator {
public:
  // `executable`: the blastfdem program (e.g. "/proc/self/exe" resolved by the caller).
  // `scratch`: where the temporary run directories go ("" = the system temp directory).
  // `runSeconds`: wall-clock limit of one run (0: none).
  SubprocessEvaluator(std::string executable, std::string modelPath, std::string scratch = "",
                      double runSeconds = 0.0);

  [[nodiscard]] RunResult run(const Overrides &overrides, const std::vector<SeriesKey> &wanted) override;
  // Each run's OpenMP threads (OMP_NUM_THREADS in its environment), so that runs on `jobs`
  // threads at once do not oversubscribe the cores; left alone when the caller's environment sets
  // OMP_NUM_THREADS, or for threads <= 0.
  void setRunThreads(int threads);

  // The path of the running program, for evaluating models with this very executable.
  static std::string selfExecutable();

private:
  std::string executable_;
  std::string modelPath_;
  std::string scratch_;
  double runSeconds_ = 0.0;
  std::vector<std::string> environment_; // the runs' environment ("NAME=value"); empty: ours
  std::mutex netcdfMutex_;               // the netCDF C library is not thread-safe
};

} // namespace blast::calib
