#include "blast/io/OutputLock.h"

#include "blast/core/Error.h"

#include <catch2/catch.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using blast::InputError;
using blast::io::OutputLock;

namespace {
fs::path freshDirectory(const std::string &name) {
  const fs::path dir =
      fs::temp_directory_path() / ("blast_lock_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir;
}
} // namespace

TEST_CASE("An output folder holds one run at a time", "[io][lock]") {
  const fs::path dir = freshDirectory("held");
  {
    const OutputLock first(dir);
    CHECK(fs::exists(dir / ".blastfdem.lock"));
    CHECK_FALSE(first.tookOverStale());
    // This process is alive: a second run into the folder is refused, naming the holder.
    try {
      const OutputLock second(dir);
      FAIL("a second lock on a held folder must be refused");
    } catch (const InputError &e) {
      CHECK_THAT(e.what(),
                 Catch::Contains("is in use by another blastfdem run (PID " + std::to_string(::getpid())));
    }
  }
  // Released at the end of the run.
  CHECK_FALSE(fs::exists(dir / ".blastfdem.lock"));
  CHECK_NOTHROW(OutputLock(dir));
  fs::remove_all(dir);
}

TEST_CASE("The lock of a run that no longer exists is taken over", "[io][lock]") {
  const fs::path dir = freshDirectory("stale");
  fs::create_directories(dir);
  // A process that has ended: a child that exits at once, reaped.
  const pid_t child = ::fork();
  if (child == 0) {
    ::_exit(0);
  }
  REQUIRE(child > 0);
  ::waitpid(child, nullptr, 0);
  std::ofstream(dir / ".blastfdem.lock") << child << "\n";
  const OutputLock lock(dir);
  CHECK(lock.tookOverStale());
  fs::remove_all(dir);
}

TEST_CASE("A new run clears the files an earlier run wrote, and only those", "[io][lock]") {
  const fs::path dir = freshDirectory("clear");
  fs::create_directories(dir / "mesh");
  for (const char *name : {"history.nc", "mesh.pvd", "mesh/solid_00012.vtu", "mesh/cracks_00003.vtu",
                           "mesh/solid_00001.vtu.tmp", "notes.txt", "mesh/my_view.vtu"}) {
    std::ofstream(dir / name) << "x";
  }
  blast::io::clearRunOutputs(dir);
  CHECK_FALSE(fs::exists(dir / "history.nc"));
  CHECK_FALSE(fs::exists(dir / "mesh.pvd"));
  CHECK_FALSE(fs::exists(dir / "mesh/solid_00012.vtu"));
  CHECK_FALSE(fs::exists(dir / "mesh/cracks_00003.vtu"));
  CHECK_FALSE(fs::exists(dir / "mesh/solid_00001.vtu.tmp"));
  CHECK(fs::exists(dir / "notes.txt"));
  CHECK(fs::exists(dir / "mesh/my_view.vtu"));
  fs::remove_all(dir);
}
