#include "blast/calib/SubprocessEvaluator.h"

#include "blast/core/Error.h"
#include "blast/io/HistoryFile.h"

#include <fcntl.h>
#include <netcdf.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

namespace blast::calib {
namespace {
namespace fs = std::filesystem;

// A series or entry a target names that the model's output does not hold.
struct MissingSeries : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string formatValue(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

// The last lines of the run's log, to say why it failed.
std::string logTail(const fs::path &log, std::size_t maxLines = 6) {
  std::ifstream in(log);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    // Progress lines end in carriage returns; keep what was printed last.
    const auto cr = line.find_last_of('\r', line.size() >= 2 ? line.size() - 2 : 0);
    if (cr != std::string::npos && cr + 1 < line.size()) {
      line = line.substr(cr + 1);
    }
    if (!line.empty()) {
      lines.push_back(line);
    }
  }
  std::string out;
  const std::size_t first = lines.size() > maxLines ? lines.size() - maxLines : 0;
  for (std::size_t i = first; i < lines.size(); ++i) {
    out += (out.empty() ? "" : " | ") + lines[i];
  }
  return out.empty() ? "(no message)" : out;
}

// The name of the second dimension of a (time, n) variable, "" for a (time) variable.
std::string entryDimension(const std::string &file, const std::string &variable) {
  int ncid = -1;
  if (nc_open(file.c_str(), NC_NOWRITE, &ncid) != NC_NOERR) {
    throw Error(file + ": cannot open");
  }
  std::string name;
  int var = -1;
  int rank = 0;
  int dims[NC_MAX_VAR_DIMS];
  if (nc_inq_varid(ncid, variable.c_str(), &var) == NC_NOERR &&
      nc_inq_varndims(ncid, var, &rank) == NC_NOERR && rank >= 2 &&
      nc_inq_vardimid(ncid, var, dims) == NC_NOERR) {
    char buffer[NC_MAX_NAME + 1];
    if (nc_inq_dimname(ncid, dims[1], buffer) == NC_NOERR) {
      name = buffer;
    }
  }
  nc_close(ncid);
  return name;
}

std::size_t entryIndex(const io::HistoryReader &reader, const std::string &file, const SeriesKey &key) {
  if (key.entry.empty()) {
    return 0;
  }
  const std::string dimension = entryDimension(file, key.variable);
  if (dimension.empty()) {
    throw Error("variable '" + key.variable + "' has no entries, but entry '" + key.entry +
                "' was asked for");
  }
  std::vector<std::string> labels;
  if (reader.hasVariable(dimension + "_name")) {
    labels = reader.labels(dimension);
  }
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] == key.entry) {
      return i;
    }
  }
  const std::size_t length = reader.dimensionLength(dimension);
  char *end = nullptr;
  const unsigned long index = std::strtoul(key.entry.c_str(), &end, 10);
  if (end != key.entry.c_str() && *end == '\0' && index < length) {
    return index;
  }
  std::string known;
  for (const auto &label : labels) {
    known += (known.empty() ? "" : ", ") + label;
  }
  throw Error("variable '" + key.variable + "' has no entry '" + key.entry + "' (its " + dimension +
              " entries: " + (known.empty() ? "indices 0.." + std::to_string(length) : known) + ")");
}
// Waits for the child; past `limit` seconds (0: none) kills it and sets `overTime`. Polls with a
// sleep that grows from 1 ms to 50 ms, so a short run is not held up and a long one costs nothing.
pid_t waitForRun(pid_t pid, double limit, int &status, bool &overTime) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto pause = std::chrono::milliseconds(1);
  for (;;) {
    const pid_t waited = waitpid(pid, &status, limit > 0.0 ? WNOHANG : 0);
    if (waited == pid || (waited < 0 && errno != EINTR)) {
      return waited;
    }
    if (waited == 0) {
      if (std::chrono::duration<double>(Clock::now() - start).count() > limit) {
        overTime = true;
        kill(pid, SIGKILL);
        pid_t reaped = -1;
        do {
          reaped = waitpid(pid, &status, 0);
        } while (reaped < 0 && errno == EINTR);
        return reaped;
      }
      std::this_thread::sleep_for(pause);
      pause = std::min(2 * pause, std::chrono::milliseconds(50));
    }
  }
}
} // namespace

SubprocessEvaluator::SubprocessEvaluator(std::string executable, std::string modelPath, std::string scratch,
                                         double runSeconds)
    : executable_(std::move(executable)), modelPath_(std::move(modelPath)), scratch_(std::move(scratch)),
      runSeconds_(runSeconds) {}

void SubprocessEvaluator::setRunThreads(int threads) {
  environment_.clear();
  if (threads <= 0 || std::getenv("OMP_NUM_THREADS") != nullptr) {
    return;
  }
  for (char **entry = environ; *entry != nullptr; ++entry) {
    environment_.emplace_back(*entry);
  }
  environment_.push_back("OMP_NUM_THREADS=" + std::to_string(threads));
}

std::string SubprocessEvaluator::selfExecutable() {
  std::error_code error;
  const auto path = fs::read_symlink("/proc/self/exe", error);
  if (error) {
    throw Error("cannot find the running executable (/proc/self/exe): " + error.message());
  }
  return path.string();
}

RunResult SubprocessEvaluator::run(const Overrides &overrides, const std::vector<SeriesKey> &wanted) {
  RunResult result;
  const fs::path base = scratch_.empty() ? fs::temp_directory_path() : fs::path(scratch_);
  std::string pattern = (base / "blastfdem-calib-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    result.message = "cannot create a temporary directory in " + base.string() + ": " + std::strerror(errno);
    return result;
  }
  const fs::path directory = pattern;
  const fs::path log = directory / "run.log";

  std::vector<std::string> args{executable_, "run", modelPath_, "-o", directory.string(), "--quiet"};
  for (const auto &[path, value] : overrides) {
    args.emplace_back("--set");
    args.push_back(path + "=" + formatValue(value));
  }
  std::vector<char *> argv;
  argv.reserve(args.size() + 1);
  for (auto &arg : args) {
    argv.push_back(arg.data());
  }
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  std::vector<char *> envp;
  for (auto &entry : environment_) {
    envp.push_back(entry.data());
  }
  envp.push_back(nullptr);
  char **const childEnvironment = environment_.empty() ? environ : envp.data();
  const int spawned =
      posix_spawn(&pid, executable_.c_str(), &actions, nullptr, argv.data(), childEnvironment);
  posix_spawn_file_actions_destroy(&actions);

  if (spawned != 0) {
    result.message = "cannot start " + executable_ + ": " + std::strerror(spawned);
  } else {
    int status = 0;
    bool overTime = false;
    const pid_t waited = waitForRun(pid, runSeconds_, status, overTime);
    if (waited < 0) {
      result.message = std::string("waitpid failed: ") + std::strerror(errno);
    } else if (overTime) {
      result.message = "the run took longer than its limit of " + formatValue(runSeconds_) +
                       " s (max_run_seconds) and was stopped: " + logTail(log);
    } else if (WIFSIGNALED(status)) {
      result.message =
          "the run was killed by signal " + std::to_string(WTERMSIG(status)) + ": " + logTail(log);
    } else if (WEXITSTATUS(status) == 2) {
      result.status = RunStatus::BadInput;
      result.message = "the model rejected its input (exit status 2): " + logTail(log);
    } else if (WEXITSTATUS(status) != 0) {
      result.message =
          "the run failed (exit status " + std::to_string(WEXITSTATUS(status)) + "): " + logTail(log);
    } else {
      const std::string history = (directory / "history.nc").string();
      try {
        const std::lock_guard lock(netcdfMutex_);
        if (!fs::exists(history)) {
          throw Error("the run wrote no " + history);
        }
        const io::HistoryReader reader(history);
        result.output.time = reader.time();
        for (const auto &key : wanted) {
          // A target naming a series or an entry the model does not write is a mistake of the
          // calibration file, the same at every point: reported as bad input, so that it stops
          // the calibration at its first run instead of failing every evaluation.
          std::size_t entry = 0;
          try {
            if (!reader.hasVariable(key.variable)) {
              throw Error("the model output has no variable '" + key.variable + "'");
            }
            entry = entryIndex(reader, history, key);
          } catch (const std::exception &e) {
            throw MissingSeries(std::string("a target asks for what the model does not write: ") + e.what());
          }
          Series series;
          series.values = reader.series(key.variable, entry);
          series.units = reader.units(key.variable);
          result.output.series[key] = std::move(series);
        }
        for (const auto &[key, series] : result.output.series) {
          for (const double value : series.values) {
            if (!std::isfinite(value)) {
              throw Error("non-finite value in " + key.text());
            }
          }
        }
        result.status = RunStatus::Ok;
      } catch (const MissingSeries &e) {
        result.status = RunStatus::BadInput;
        result.message = e.what();
      } catch (const std::exception &e) {
        result.status = RunStatus::Failed;
        result.message = e.what();
      }
    }
  }
  std::error_code ignored;
  fs::remove_all(directory, ignored);
  return result;
}

} // namespace blast::calib
