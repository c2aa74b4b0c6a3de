#include "blast/io/OutputLock.h"

#include "blast/core/Error.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <fstream>
#include <regex>

namespace blast::io {
namespace {

constexpr const char *kLockName = ".blastfdem.lock";

// True when the process exists (kill with signal 0 probes without sending anything; EPERM: it
// exists but belongs to someone else).
bool alive(long pid) {
  return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

long holderOf(const std::filesystem::path &lock) {
  std::ifstream in(lock);
  long pid = 0;
  in >> pid;
  return in ? pid : 0;
}

} // namespace

OutputLock::OutputLock(const std::filesystem::path &directory) : path_(directory / kLockName) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) {
    throw InputError("-o: cannot create the output directory '" + directory.string() +
                     "': " + error.message());
  }
  // Two tries: the second after removing a stale lock.
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd >= 0) {
      const std::string pid = std::to_string(::getpid()) + "\n";
      const bool written = ::write(fd, pid.data(), pid.size()) == static_cast<ssize_t>(pid.size());
      ::close(fd);
      if (!written) {
        std::filesystem::remove(path_, error);
        throw InputError("-o: cannot write the lock file '" + path_.string() + "'");
      }
      return;
    }
    if (errno != EEXIST) {
      throw InputError("-o: cannot create the lock file '" + path_.string() + "'");
    }
    const long holder = holderOf(path_);
    if (alive(holder)) {
      throw InputError("-o: '" + directory.string() + "' is in use by another blastfdem run (PID " +
                       std::to_string(holder) + ", lock " + path_.string() +
                       "); wait for it to end or choose another output directory");
    }
    // A run that was killed left its lock: take it over.
    std::filesystem::remove(path_, error);
    stale_ = true;
  }
  throw InputError("-o: cannot take the lock file '" + path_.string() + "' (another run took it first)");
}

OutputLock::~OutputLock() {
  // Only our own lock: never one a later run took over after a (mistaken) stale decision.
  if (holderOf(path_) == static_cast<long>(::getpid())) {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
}

void clearRunOutputs(const std::filesystem::path &directory) {
  std::error_code ignored;
  std::filesystem::remove(directory / "history.nc", ignored);
  std::filesystem::remove(directory / "mesh.pvd", ignored);
  std::filesystem::remove(directory / "mesh.pvd.tmp", ignored);
  std::filesystem::remove(directory / "restart.nc", ignored);
  std::filesystem::remove(directory / "restart.nc.tmp", ignored);
  std::filesystem::remove(directory / "history.nc.before-restart", ignored);
  const auto mesh = directory / "mesh";
  if (!std::filesystem::is_directory(mesh, ignored)) {
    return;
  }
  static const std::regex snapshot(R"((solid|cracks)_\d+\.vtu(\.tmp)?)");
  for (const auto &entry : std::filesystem::directory_iterator(mesh, ignored)) {
    if (entry.is_regular_file(ignored) && std::regex_match(entry.path().filename().string(), snapshot)) {
      std::filesystem::remove(entry.path(), ignored);
    }
  }
}

} // namespace blast::io
