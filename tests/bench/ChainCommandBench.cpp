// `blastfdem run` on a chain of N chambers (the chain of NetworkBench.cpp, written as a model
// file) against the same model integrated in-process: what reading, building and recording add
// to the integration. Target: the whole process at most 1.5x the integration alone, flat in N
// and in the number of history records (each record is one network evaluation).
//
// The chain is written as YAML lists, or as the tables a model may name instead
// (`chambers: {table: chambers.csv}`): yaml-cpp's scanner alone takes ~0.4 s for the 2 MB of YAML
// of 10 000 chambers, about the whole integration's time, so only tables leave room for 1.5x.
//
// Counters (seconds of CPU time, the machine being shared; wall times alongside):
//   command_cpu    the whole `blastfdem run` process (child CPU time)
//   read_cpu       in-process: YAML file read and network built (conduit tables included)
//   integrate_cpu  in-process: NetworkIntegrator::advanceTo through the same output times
//   ratio          command_cpu / integrate_cpu
//   ratio_built    command_cpu / (read_cpu + integrate_cpu): what recording and the process add
#include "blast/gas/GasModel.h"
#include "blast/gas/NetworkIntegrator.h"

#include <benchmark/benchmark.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace blast::gas;

namespace {
constexpr double kEndTime = 0.02; // s, as BM_ChainRun

// The chain of NetworkBench.cpp: chamber 0 at 10 bar, the others at 1-2 bar, 1500 K, each joined
// to the next by a crack-like duct with friction; the last vents to the atmosphere. Written as YAML
// lists, or (tables = true) as the two tables the lists name: `chambers: {table: chambers.csv}`.
void writeChainModel(const std::filesystem::path &path, int chambers, int records, bool tables) {
  const std::filesystem::path folder = path.parent_path();
  std::ofstream out(path);
  std::ofstream chamberTable;
  std::ofstream conduitTable;
  out.precision(17);
  out << "title: chain of " << chambers << " chambers\n"
      << "eos: {model: ideal-gas, gamma: 1.25, gas_constant: 300.0}\n";
  if (tables) {
    out << "chambers: {table: chambers.csv}\nconduits: {table: conduits.csv}\n";
    chamberTable.open(folder / "chambers.csv");
    chamberTable.precision(17);
    chamberTable << "name,volume,pressure,temperature,reservoir\n";
    conduitTable.open(folder / "conduits.csv");
    conduitTable << "name,from,to,inlet_area,length,hydraulic_diameter,friction\n";
  } else {
    out << "chambers:\n";
  }
  for (int i = 0; i < chambers; ++i) {
    const double pressure = i == 0 ? 1e6 : 1e5 * (2.0 - static_cast<double>(i) / chambers);
    if (tables) {
      chamberTable << 'c' << i << ",1.0e-3," << pressure << ",1500.0,\n";
    } else {
      out << "  - {name: c" << i << ", volume: 1.0e-3, pressure: " << pressure << ", temperature: 1500.0}\n";
    }
  }
  if (tables) {
    chamberTable << "atmosphere,,,,true\n";
  } else {
    out << "  - {name: atmosphere, reservoir: true}\nconduits:\n";
  }
  for (int i = 0; i < chambers; ++i) {
    const std::string to = i + 1 < chambers ? "c" + std::to_string(i + 1) : std::string("atmosphere");
    if (tables) {
      conduitTable << 'k' << i << ",c" << i << ',' << to << ",2.0e-5,0.05,2.0e-3,0.03\n";
    } else {
      out << "  - {name: k" << i << ", from: c" << i << ", to: " << to
          << ", inlet_area: 2.0e-5, length: 0.05, hydraulic_diameter: 2.0e-3, friction: 0.03}\n";
    }
  }
  out << "solver: {end_time: " << kEndTime << ", relative_tolerance: 1.0e-6, absolute_tolerance: 1.0e-8}\n"
      << "output: {interval: " << kEndTime / records << "}\n";
  if (!out || (tables && (!chamberTable || !conduitTable))) {
    throw std::runtime_error("could not write " + path.string());
  }
}

double processCpu() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

double childrenCpu() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  auto seconds = [](const timeval &t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// Runs a program and waits for it; its exit status, or -1 when it could not run.
int runProgram(const std::vector<std::string> &arguments) {
  std::vector<char *> argv;
  for (const auto &argument : arguments) {
    argv.push_back(const_cast<char *>(argument.c_str()));
  }
  argv.push_back(nullptr);
  pid_t child = 0;
  if (posix_spawn(&child, argv[0], nullptr, nullptr, argv.data(), environ) != 0) {
    return -1;
  }
  int status = 0;
  if (waitpid(child, &status, 0) != child || !WIFEXITED(status)) {
    return -1;
  }
  return WEXITSTATUS(status);
}

double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void BM_ChainCommand(benchmark::State &state) {
  const auto chambers = static_cast<int>(state.range(0));
  const auto records = static_cast<int>(state.range(1));
  const bool tables = state.range(2) != 0;
  const std::filesystem::path directory =
      std::filesystem::temp_directory_path() / ("blast-chain-bench-" + std::to_string(getpid()));
  std::filesystem::create_directories(directory);
  const std::filesystem::path model = directory / "chain.yaml";
  writeChainModel(model, chambers, records, tables);
  // Spawned directly, not through std::system: the shell's start is not `blastfdem run`'s.
  const std::vector<std::string> arguments{
      BLAST_PROGRAM, "run", model.string(), "-o", (directory / "out").string(), "-q"};
  const std::string command = std::string(BLAST_PROGRAM) + " run " + model.string() + " -o out -q";
  double commandCpu = 0.0, commandWall = 0.0, readCpu = 0.0, integrateCpu = 0.0, integrateWall = 0.0;
  for (auto _ : state) {
    // In-process: the same model, the same output times, no history.
    double cpu = processCpu();
    const auto root = blast::io::InputNode::loadFile(model.string());
    GasModel loaded = loadGasModel(root, EosRegistry::withBuiltins());
    readCpu = processCpu() - cpu;
    NetworkIntegrator integrator(*loaded.network, loaded.integrator);
    cpu = processCpu();
    double wall = wallNow();
    for (int k = 1; k <= records; ++k) {
      integrator.advanceTo(std::min(loaded.endTime, k * loaded.outputInterval));
    }
    integrateCpu = processCpu() - cpu;
    integrateWall = wallNow() - wall;
    benchmark::DoNotOptimize(integrator.state().data());

    cpu = childrenCpu();
    wall = wallNow();
    if (runProgram(arguments) != 0) {
      state.SkipWithError(("failed: " + command).c_str());
      break;
    }
    commandCpu = childrenCpu() - cpu;
    commandWall = wallNow() - wall;
  }
  std::filesystem::remove_all(directory);
  state.counters["command_cpu"] = commandCpu;
  state.counters["command_wall"] = commandWall;
  state.counters["read_cpu"] = readCpu;
  state.counters["integrate_cpu"] = integrateCpu;
  state.counters["integrate_wall"] = integrateWall;
  state.counters["ratio"] = commandCpu / integrateCpu;
  state.counters["ratio_built"] = commandCpu / (readCpu + integrateCpu);
}
} // namespace

// Arguments: chambers, history records, lists as tables (1) or YAML (0).
BENCHMARK(BM_ChainCommand)
    ->Args({1000, 2, 0})
    ->Args({1000, 1000, 0})
    ->Args({10000, 2, 0})
    ->Args({10000, 100, 0})
    ->Args({1000, 2, 1})
    ->Args({1000, 1000, 1})
    ->Args({10000, 2, 1})
    ->Args({10000, 100, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
