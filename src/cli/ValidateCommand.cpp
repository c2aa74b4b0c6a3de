// `blastfdem validate [CASE...] [-o OUT] [--suite DIR]`: runs the validation suite. Each case is a
// folder of the suite with a case.yaml (its model runs) and a plot script that compares the runs
// with the reference data, draws the figures and writes its part of the report.
#include "Commands.h"
#include "blast/core/Error.h"
#include "blast/io/InputNode.h"

#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef BLAST_SOURCE_VALIDATION_DIR
#define BLAST_SOURCE_VALIDATION_DIR "validation"
#endif

namespace blast::cli {
namespace {
namespace fs = std::filesystem;

struct ValidateArguments {
  std::vector<std::string> cases;
  std::string output = "validation-out";
  std::string suite = BLAST_SOURCE_VALIDATION_DIR;
  std::string python = "/usr/bin/python3";
};

struct CaseResult {
  std::string name;
  std::string title;
  bool passed = false;
  double seconds = 0.0;
  std::string failure;
};

std::string shellQuote(const std::string &text) {
  std::string quoted = "'";
  for (const char c : text) {
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return quoted + "'";
}

std::string executablePath() {
  std::error_code error;
  const auto path = fs::read_symlink("/proc/self/exe", error);
  return error ? std::string("blastfdem") : path.string();
}

CaseResult runCase(const fs::path &caseDir, const fs::path &outDir, const ValidateArguments &arguments) {
  CaseResult result;
  result.name = caseDir.filename().string();
  const auto start = std::chrono::steady_clock::now();
  const io::InputNode spec = io::InputNode::loadFile((caseDir / "case.yaml").string());
  result.title = spec.text("title");
  const std::string script = spec.text("script");
  (void)spec.text("description", "");
  (void)spec.flag("long", false);
  struct Run {
    std::string name;
    std::string model;
    std::vector<std::string> overrides;
  };
  std::vector<Run> runs;
  for (const auto &node : spec.optionalList("runs")) {
    Run run;
    run.name = node.text("name");
    run.model = (caseDir / node.text("model")).lexically_normal().string();
    if (node.has("set")) {
      run.overrides = node.texts("set");
    }
    runs.push_back(run);
  }
  spec.checkUnknownKeys();
  fs::create_directories(outDir / "runs");
  std::fprintf(stderr, "validate %s: %zu model runs\n", result.name.c_str(), runs.size());
  for (const auto &run : runs) {
    int status = 0;
    try {
      status = runModelFile(run.model, (outDir / "runs" / run.name).string(), run.overrides, true);
    } catch (const InputError &) {
      throw;
    } catch (const std::exception &e) {
      throw std::runtime_error("model run '" + run.name + "': " + e.what());
    }
    if (status != 0) {
      result.failure = "model run '" + run.name + "' exited with status " + std::to_string(status);
      return result;
    }
  }
  // The script gets: the case folder, the output folder, and the blastfdem executable (for
  // cases that call `blastfdem flow` or run further models themselves).
  const std::string command = shellQuote(arguments.python) + " " + shellQuote((caseDir / script).string()) +
                              " " + shellQuote(caseDir.string()) + " " + shellQuote(outDir.string()) + " " +
                              shellQuote(executablePath());
  const int status = std::system(command.c_str());
  result.passed = status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!result.passed) {
    result.failure = "comparison script failed or found values out of tolerance (status " +
                     std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

int validate(const ValidateArguments &arguments) {
  const fs::path suite = fs::absolute(arguments.suite);
  if (!fs::is_directory(suite)) {
    throw InputError(arguments.suite, 0, "--suite", "the validation suite folder does not exist");
  }
  std::vector<fs::path> cases;
  for (const auto &entry : fs::directory_iterator(suite)) {
    if (entry.is_directory() && fs::exists(entry.path() / "case.yaml")) {
      cases.push_back(entry.path());
    }
  }
  std::sort(cases.begin(), cases.end());
  // A long case (`long: true`, e.g. the coupled Example 3's 15 ms) runs only when named: the suite
  // as a whole stays a job of minutes. The report lists it with how to run it.
  std::vector<std::string> longCases;
  if (arguments.cases.empty()) {
    std::vector<fs::path> suiteCases;
    for (const auto &caseDir : cases) {
      const io::InputNode spec = io::InputNode::loadFile((caseDir / "case.yaml").string());
      if (spec.flag("long", false)) {
        longCases.push_back(caseDir.filename().string());
      } else {
        suiteCases.push_back(caseDir);
      }
    }
    cases = suiteCases;
  }
  if (!arguments.cases.empty()) {
    std::vector<fs::path> chosen;
    for (const auto &name : arguments.cases) {
      const auto found =
          std::find_if(cases.begin(), cases.end(), [&](const fs::path &p) { return p.filename() == name; });
      if (found == cases.end()) {
        std::string known;
        for (const auto &p : cases) {
          known += (known.empty() ? "" : ", ") + p.filename().string();
        }
        throw InputError("", 0, "CASE", "no validation case '" + name + "'; cases: " + known);
      }
      chosen.push_back(*found);
    }
    cases = chosen;
  }
  const fs::path out = fs::absolute(arguments.output);
  fs::create_directories(out);
  std::vector<CaseResult> results;
  for (const auto &caseDir : cases) {
    CaseResult result;
    const auto caseStart = std::chrono::steady_clock::now();
    try {
      result = runCase(caseDir, out / caseDir.filename(), arguments);
    } catch (const InputError &) {
      throw;
    } catch (const std::exception &e) {
      result.name = caseDir.filename().string();
      result.failure = e.what();
      result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - caseStart).count();
    }
    std::fprintf(stderr, "validate %s: %s (%.1f s)%s%s\n", result.name.c_str(),
                 result.passed ? "PASS" : "FAIL", result.seconds, result.failure.empty() ? "" : ": ",
                 result.failure.c_str());
    results.push_back(result);
  }

  // report.md: a summary table, then each case's own section (its report.md fragment).
  const fs::path reportPath = out / "report.md";
  const fs::path partial = out / "report.md.tmp";
  {
    std::ofstream report(partial);
    const std::time_t now = std::time(nullptr);
    char stamp[64];
    std::strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    report << "# blastfdem validation report\n\nGenerated " << stamp << " by `blastfdem validate`.\n\n";
    report << "| case | title | result | time (s) |\n|---|---|---|---|\n";
    for (const auto &r : results) {
      report << "| " << r.name << " | " << r.title << " | " << (r.passed ? "pass" : "**FAIL**") << " | "
             << std::fixed << std::setprecision(1) << r.seconds << " |\n";
    }
    for (const auto &name : longCases) {
      report << "| " << name << " | a long case, run only when named: `blastfdem validate " << name
             << "` | not run | |\n";
    }
    for (const auto &r : results) {
      report << "\n";
      const fs::path fragment = out / r.name / "report.md";
      if (fs::exists(fragment)) {
        std::ifstream in(fragment);
        report << in.rdbuf() << "\n";
      } else {
        report << "## " << r.name << "\n\nNo report: " << r.failure << "\n";
      }
      if (!r.failure.empty()) {
        report << "\n**" << r.name << " failed:** " << r.failure << "\n";
      }
    }
  }
  fs::rename(partial, reportPath);
  const auto failed =
      std::count_if(results.begin(), results.end(), [](const CaseResult &r) { return !r.passed; });
  std::printf("validation: %zu cases, %ld failed; report %s\n", results.size(), static_cast<long>(failed),
              reportPath.string().c_str());
  for (const auto &name : longCases) {
    std::printf("validation: the long case %s was not run (run it by name: blastfdem validate %s)\n",
                name.c_str(), name.c_str());
  }
  return failed == 0 ? 0 : 1;
}
} // namespace

void addValidateCommand(CLI::App &app, CommandAction &chosen) {
  auto arguments = std::make_shared<ValidateArguments>();
  CLI::App *command = app.add_subcommand("validate", "Run the validation suite: figures and report.md");
  command->add_option("cases", arguments->cases, "Cases to run (folder names); all when none given");
  command->add_option("-o,--output", arguments->output, "Output folder")->capture_default_str();
  command->add_option("--suite", arguments->suite, "Validation suite folder")->capture_default_str();
  command->add_option("--python", arguments->python, "Python interpreter with matplotlib and netCDF4")
      ->capture_default_str();
  command->callback([arguments, &chosen] { chosen = [arguments] { return validate(*arguments); }; });
}

} // namespace blast::cli
