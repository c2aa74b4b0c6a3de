// `blastfdem calibrate CALIB.yaml [-o OUT] [--jobs N]`: fits model parameters to reference
// curves and scalars by running this very program on the model (see blast::calib).
#include "Commands.h"

#include <cstdio>
#include <memory>
#include <string>

#ifdef BLAST_HAVE_CALIB
#include "blast/calib/Calibration.h"
#include "blast/calib/CalibrationSpec.h"
#include "blast/calib/SubprocessEvaluator.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <thread>
#include <vector>
#endif

namespace blast::cli {
namespace {
struct CalibrateOptions {
  std::string file;
  std::string output;
  int jobs = 0;
  bool quiet = false;
  std::string plot;
  bool noPlot = false;
};

#ifdef BLAST_HAVE_CALIB
namespace fs = std::filesystem;

// The figure script: given, or shipped beside the calibration file (or one level up).
std::string findPlotScript(const CalibrateOptions &options) {
  if (!options.plot.empty()) {
    return options.plot;
  }
  const fs::path dir = fs::absolute(options.file).parent_path();
  for (const fs::path &candidate : {dir / "plot_calibration.py", dir.parent_path() / "plot_calibration.py"}) {
    if (fs::exists(candidate)) {
      return candidate.string();
    }
  }
  return "";
}

int runPlot(const std::string &script, const std::string &output) {
  std::vector<std::string> args{"/usr/bin/python3", script, output};
  std::vector<char *> argv;
  argv.reserve(args.size() + 1);
  for (auto &arg : args) {
    argv.push_back(arg.data());
  }
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) {
    return -1;
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status)) {
    return -1;
  }
  return WEXITSTATUS(status);
}

int runCalibrate(const CalibrateOptions &options) {
  calib::CalibrationSpec spec = calib::CalibrationSpec::load(options.file);
  if (options.jobs > 0) {
    spec.jobs = options.jobs;
  }
  const std::string output =
      options.output.empty() ? fs::path(options.file).stem().string() + "-calibration" : options.output;
  calib::SubprocessEvaluator evaluator(calib::SubprocessEvaluator::selfExecutable(), spec.modelPath, "",
                                       spec.maxRunSeconds);
  // The cores shared among the runs that go at once.
  evaluator.setRunThreads(
      std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / std::max(1, spec.jobs)));
  calib::Calibration calibration(spec, evaluator, options.quiet ? nullptr : stderr);
  const calib::CalibrationResult result = calibration.run();
  calibration.writeOutputs(result, output);
  if (!options.quiet) {
    std::fprintf(
        stderr,
        "calibrate: best objective %.6e after %zu evaluations (%.2f evaluations/s, %d model runs in %.1f s); "
        "results in %s\n",
        result.best.ok ? result.best.objective : result.initial.objective, result.history.size(),
        result.evaluationsPerSecond(), result.modelRuns, result.seconds, output.c_str());
  }
  if (!options.noPlot && (!spec.curves.empty() || !spec.scalars.empty())) {
    const std::string script = findPlotScript(options);
    if (script.empty()) {
      std::fprintf(stderr, "calibrate: no plot_calibration.py found; pass --plot SCRIPT for the figures\n");
    } else if (runPlot(script, output) != 0) {
      std::fprintf(
          stderr, "calibrate: warning: the figure script %s failed (needs /usr/bin/python3 and matplotlib)\n",
          script.c_str());
    }
  }
  return result.best.ok ? 0 : 1;
}
#else
int runCalibrate(const CalibrateOptions &) {
  std::fprintf(stderr,
               "blastfdem: this build has no calibration (configure with BLAST_BUILD_CALIB=ON and NLopt)\n");
  return 1;
}
#endif
} // namespace

void addCalibrateCommand(CLI::App &app, CommandAction &chosen) {
  auto options = std::make_shared<CalibrateOptions>();
  CLI::App *command =
      app.add_subcommand("calibrate", "Fit model parameters to reference curves and scalars (NLopt)");
  command->add_option("CALIB", options->file, "Calibration file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("-o,--output", options->output, "Output directory (default: <CALIB stem>-calibration)");
  command->add_option("--jobs", options->jobs, "Parallel model runs (overrides the file's `jobs`)")
      ->check(CLI::Range(1, 1024));
  command->add_flag("-q,--quiet", options->quiet, "No progress and no summary on stderr");
  command->add_option(
      "--plot", options->plot,
      "Figure script (default: plot_calibration.py beside the calibration file or one level up)");
  command->add_flag("--no-plot", options->noPlot, "Write no figures");
  command->callback([&chosen, options] { chosen = [options] { return runCalibrate(*options); }; });
}

} // namespace blast::cli
