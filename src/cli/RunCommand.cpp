// `blastfdem run MODEL.yaml [-o OUT] [--set PATH=VALUE ...] [--quiet]`: a model whose root has a
// `coupling:` block runs the gas network and the solid together, one with only a `solid:` block
// the FEM/DEM solid; otherwise it is a gas-network model.
#include "Commands.h"
#include "blast/core/Error.h"
#include "blast/gas/GasRun.h"
#include "blast/io/InputNode.h"
#include "blast/io/OutputLock.h"

#ifdef BLAST_HAVE_SOLID
#include "blast/solid/SolidRun.h"
#endif
#ifdef BLAST_HAVE_COUPLING
#include "blast/coupling/CoupledRun.h"
#endif

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace blast::cli {
namespace {
struct RunArguments {
  std::string model;
  std::string output = "out";
  std::vector<std::string> overrides;
  bool quiet = false;
};

} // namespace

int runModelFile(const std::string &model, const std::string &outputDirectory,
                 const std::vector<std::string> &overrides, bool quiet) {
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
  io::clearRunOutputs(outputDirectory);
  if (root.has("coupling")) {
#ifdef BLAST_HAVE_COUPLING
    coupling::CoupledRunOptions options;
    options.outputDirectory = outputDirectory;
    options.quiet = quiet;
    (void)coupling::runCoupledModel(root, options);
    return 0;
#else
    root.fail("coupling", "this blastfdem was built without the coupling library (it needs the solid)");
#endif
  }
  if (root.has("solid")) {
#ifdef BLAST_HAVE_SOLID
    solid::SolidRunOptions options;
    options.outputDirectory = outputDirectory;
    options.quiet = quiet;
    return solid::runSolidModel(root, options);
#else
    root.fail("solid", "this blastfdem was built without the solid library (BLAST_BUILD_SOLID=OFF)");
#endif
  }
  gas::GasRunOptions options;
  options.outputDirectory = outputDirectory;
  options.quiet = quiet;
  (void)gas::runGasModel(root, options);
  return 0;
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
  run->callback([arguments, &chosen] {
    chosen = [arguments] {
      return runModelFile(arguments->model, arguments->output, arguments->overrides, arguments->quiet);
    };
  });
}

} // namespace blast::cli
