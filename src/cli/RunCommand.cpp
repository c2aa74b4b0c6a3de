// `blastfdem run MODEL.yaml [-o OUT] [--set PATH=VALUE ...] [--quiet] [--check | --keys]`: a model whose root
// has a `coupling:` block runs the gas network and the solid together, one with only a `solid:` block the
// FEM/DEM solid; otherwise it is a gas-network model.
#include "Commands.h"
#include "blast/core/Error.h"
#include "blast/gas/GasRun.h"
#include "blast/io/InputNode.h"
#include "blast/io/OutputLock.h"
#include "blast/io/RunCheckpoint.h"

#ifdef BLAST_HAVE_SOLID
#include "blast/solid/SolidRun.h"
#endif
#ifdef BLAST_HAVE_COUPLING
#include "blast/coupling/CoupledRun.h"
#endif

#include <cstdio>
#include <filesystem>
#include <memory>
#include <regex>
#include <string>
#include <vector>

namespace blast::cli {
namespace {
struct RunArguments {
  std::string model;
  std::string output = "out";
  std::vector<std::string> overrides;
  bool quiet = false;
  bool check = false;
  bool keys = false;
  io::CheckpointOptions checkpoint;
};

// Reads the model and runs the reader of its kind (a `coupling:` block: gas and solid together;
// a `solid:` block alone: the FEM/DEM solid; otherwise a gas network), or with `checkOnly` only
// reads, builds and checks it.
int dispatch(const io::InputNode &root, const std::string &outputDirectory, bool quiet, bool checkOnly,
             const io::CheckpointOptions &checkpoint = {}) {
  if (root.has("coupling")) {
#ifdef BLAST_HAVE_COUPLING
    coupling::CoupledRunOptions options;
    options.outputDirectory = outputDirectory;
    options.quiet = quiet;
    options.checkOnly = checkOnly;
    options.checkpoint = checkpoint;
    (void)coupling::runCoupledModel(root, options);
    return 0;
#else
    root.fail("coupling", "this blastfdem was built without the coupling library (it needs the solid)");
#endif
  }
  if (root.has("solid")) {
    // A solid with a gas network but no coupling block: say what is missing, not that the gas's
    // keys are unknown to a solid model.
    for (const char *gasKey : {"chambers", "eos", "conduits", "charges"}) {
      if (root.has(gasKey)) {
        root.fail(gasKey, "a model with a solid and a gas network needs a `coupling` block that joins them "
                          "(which boundary bounds which chamber); without it, a solid model has no `" +
                              std::string(gasKey) + "`");
      }
    }
#ifdef BLAST_HAVE_SOLID
    solid::SolidRunOptions options;
    options.outputDirectory = outputDirectory;
    options.quiet = quiet;
    options.checkOnly = checkOnly;
    options.checkpoint = checkpoint;
    return solid::runSolidModel(root, options);
#else
    root.fail("solid", "this blastfdem was built without the solid library (BLAST_BUILD_SOLID=OFF)");
#endif
  }
  gas::GasRunOptions options;
  options.outputDirectory = outputDirectory;
  options.quiet = quiet;
  options.checkOnly = checkOnly;
  options.checkpoint = checkpoint;
  (void)gas::runGasModel(root, options);
  return 0;
}

// `--check` and `--keys`: the model read, built and checked; with `--keys`, every key its readers
// took for this model, with its value in the file, its default ("(none)": the reader has no
// default, the key is required or its absence means something), what is allowed and its unit.
// Keys of blocks the file leaves out are not read, so not listed.
int checkModelFile(const std::string &model, const std::vector<std::string> &overrides, bool keys) {
  const io::InputNode root = io::InputNode::loadFile(model, overrides);
  (void)dispatch(root, "", true, true);
  if (keys) {
    std::printf("%-48s  %-16s  %-14s  %-28s  %s\n", "key", "value", "default", "allowed", "unit");
    for (const auto &key : root.keysRead()) {
      // As --set takes it: a list entry by its index ("chambers.0.pressure").
      const std::string path = std::regex_replace(key.path, std::regex(R"(\[(\d+)\])"), ".$1");
      std::printf("%-48s  %-16s  %-14s  %-28s  %s\n", path.c_str(),
                  key.value.empty() ? "-" : key.value.c_str(), key.fallback.c_str(), key.allowed.c_str(),
                  key.unit.c_str());
    }
  } else {
    std::printf("%s: the model reads and builds; every key is known and in range\n", model.c_str());
  }
  return 0;
}
} // namespace

int runModelFile(const std::string &model, const std::string &outputDirectory,
                 const std::vector<std::string> &overrides, bool quiet,
                 const io::CheckpointOptions &checkpoint) {
  // Bad usage, refused before anything runs (exit 2).
  if (outputDirectory.empty()) {
    throw InputError("-o: the output directory must not be empty");
  }
  if (std::filesystem::exists(outputDirectory) && !std::filesystem::is_directory(outputDirectory)) {
    throw InputError("-o: '" + outputDirectory + "' is an existing file, not a directory");
  }
  const io::InputNode root = io::InputNode::loadFile(model, overrides);
  // One run per folder; the files an earlier run left there go before this one writes its own.
  const io::OutputLock lock(outputDirectory);
  if (lock.tookOverStale() && !quiet) {
    std::fprintf(stderr, "blastfdem: took over the lock of a run that no longer exists (%s)\n",
                 lock.path().string().c_str());
  }
  // A restart into the folder of its restart file continues that run's files; it rewrites them.
  std::error_code error;
  const auto restartFolder = checkpoint.restartFrom.parent_path();
  const bool continuesInPlace =
      !checkpoint.restartFrom.empty() &&
      std::filesystem::equivalent(restartFolder.empty() ? std::filesystem::path(".") : restartFolder,
                                  outputDirectory, error);
  io::CheckpointOptions resume = checkpoint;
  if (checkpoint.restartFrom.empty()) {
    io::clearRunOutputs(outputDirectory);
  } else {
    resume.clearOutputs = !continuesInPlace; // once the restart file is found to fit the model
  }
  return dispatch(root, outputDirectory, quiet, false, resume);
}

void addRunCommand(CLI::App &app, CommandAction &chosen) {
  auto arguments = std::make_shared<RunArguments>();
  CLI::App *run = app.add_subcommand("run", "Run a model file; writes OUT/history.nc (and mesh snapshots)");
  run->add_option("model", arguments->model, "Model file (YAML)")->required()->check(CLI::ExistingFile);
  run->add_option("-o,--output", arguments->output, "Output directory")->capture_default_str();
  run->add_option("--set", arguments->overrides,
                  "Override a model value before it is read: PATH=VALUE, e.g. eos.gamma=1.2, "
                  "conduits.muzzle.friction=0.01, charges.0.mass=0.005")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  run->add_flag("-q,--quiet", arguments->quiet, "No progress and no summary");
  run->add_option("--checkpoint-every", arguments->checkpoint.every,
                  "Write OUT/restart.nc after a record once SECONDS of wall time have passed since the last "
                  "one (0: after every record), and after the last record")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--restart", arguments->checkpoint.restartFrom,
                  "Continue the run that wrote this restart file (the same model; solver.end_time may "
                  "change), its history.nc beside it")
      ->check(CLI::ExistingFile);
  run->add_flag("--check", arguments->check, "Read, build and check the model; run nothing, write nothing");
  run->add_flag(
      "--keys", arguments->keys,
      "As --check, then list every key the model takes: its value, default, allowed range and unit");
  run->callback([arguments, &chosen] {
    chosen = [arguments] {
      if (arguments->check || arguments->keys) {
        return checkModelFile(arguments->model, arguments->overrides, arguments->keys);
      }
      return runModelFile(arguments->model, arguments->output, arguments->overrides, arguments->quiet,
                          arguments->checkpoint);
    };
  });
}

} // namespace blast::cli
