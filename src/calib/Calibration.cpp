#include "blast/calib/Calibration.h"

#include "ModelPath.h"
#include "blast/core/Error.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>

namespace blast::calib {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string num(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

// Wall-clock figures need no more than three digits.
std::string brief(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

std::string csvField(const std::string &text) {
  if (text.find_first_of(",\"\n") == std::string::npos) {
    return text;
  }
  std::string out = "\"";
  for (const char c : text) {
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return out + "\"";
}

std::string describePoint(const std::vector<Parameter> &parameters, std::span<const double> x) {
  std::string out;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    out += (i == 0 ? "" : " ") + parameters[i].path + "=" + num(x[i]);
  }
  return out;
}

std::ofstream openOutput(const fs::path &path) {
  std::ofstream out(path);
  if (!out) {
    throw Error("cannot write " + path.string());
  }
  return out;
}

// Adds `path` = value to a YAML tree shaped like the model: list entries addressed by name
// become list items carrying that name, so the snippet can be pasted over the model.
void addNested(YAML::Node &out, const YAML::Node &model, const std::string &path, double value) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(path);
  while (std::getline(in, part, '.')) {
    parts.push_back(part);
  }
  // yaml-cpp: `a = b` on nodes overwrites what a refers to; reset() moves the handle.
  YAML::Node modelNode;
  modelNode.reset(model);
  YAML::Node cursor;
  cursor.reset(out);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const bool last = i + 1 == parts.size();
    const std::string &key = parts[i];
    if (modelNode.IsSequence()) {
      // The model's entry (by name, else by index), and the same entry in the output.
      const YAML::Node &constModel = modelNode;
      YAML::Node entry;
      bool found = false;
      std::string name;
      for (std::size_t k = 0; k < constModel.size() && !found; ++k) {
        const YAML::Node candidate = constModel[k];
        if (candidate.IsMap() && candidate["name"] && candidate["name"].as<std::string>() == key) {
          entry.reset(candidate);
          name = key;
          found = true;
        }
      }
      if (!found && key.find_first_not_of("0123456789") == std::string::npos &&
          std::stoul(key) < constModel.size()) {
        entry.reset(constModel[std::stoul(key)]);
        name = entry.IsMap() && entry["name"] ? entry["name"].as<std::string>() : key;
        found = true;
      }
      const std::string label = found ? name : key;
      YAML::Node item;
      bool have = false;
      for (std::size_t k = 0; k < cursor.size() && !have; ++k) {
        if (cursor[k]["name"] && cursor[k]["name"].as<std::string>() == label) {
          item.reset(cursor[k]);
          have = true;
        }
      }
      if (!have) {
        YAML::Node fresh(YAML::NodeType::Map);
        fresh["name"] = label;
        cursor.push_back(fresh);
        item.reset(cursor[cursor.size() - 1]);
      }
      cursor.reset(item);
      modelNode.reset(entry);
      if (last) {
        break;
      }
      continue;
    }
    if (last) {
      cursor[key] = num(value); // ten digits: what the optimiser's tolerance can resolve
      break;
    }
    const YAML::Node &constModel = modelNode;
    const YAML::Node nextModel = constModel.IsMap() ? constModel[key] : YAML::Node();
    if (!cursor[key]) {
      cursor[key] =
          nextModel.IsSequence() ? YAML::Node(YAML::NodeType::Sequence) : YAML::Node(YAML::NodeType::Map);
    }
    YAML::Node child = cursor[key];
    cursor.reset(child);
    modelNode.reset(nextModel);
  }
}
} // namespace

double CalibrationResult::evaluationsPerSecond() const {
  return seconds > 0.0 ? static_cast<double>(history.size()) / seconds : 0.0;
}

Calibration::Calibration(const CalibrationSpec &spec, ModelEvaluator &evaluator, std::FILE *progress)
    : spec_(spec), evaluator_(evaluator), progress_(progress),
      objective_(spec.parameters, spec.curves, spec.scalars, spec.failurePenalty, spec.fixed) {}

CalibrationResult Calibration::run() {
  const auto start = Clock::now();
  const ParallelRunner runner(evaluator_, spec_.jobs);
  const auto &parameters = objective_.parameters();
  const std::size_t n = parameters.size();
  CalibrationResult result;

  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  std::mutex recording; // global islands evaluate from several threads
  auto record = [&](const Evaluation &evaluation, const std::string &phase) {
    const std::lock_guard lock(recording);
    if (evaluation.ok && (!result.best.ok || evaluation.objective < result.best.objective)) {
      result.best = evaluation;
    }
    HistoryEntry entry;
    entry.evaluation = static_cast<int>(result.history.size());
    entry.phase = phase;
    entry.parameters = evaluation.parameters;
    entry.objective = evaluation.objective;
    entry.ok = evaluation.ok;
    entry.bestSoFar = result.best.ok ? result.best.objective : evaluation.objective;
    entry.seconds = elapsed();
    result.history.push_back(entry);
    result.modelRuns += static_cast<int>(objective_.runs().size());
    if (progress_ != nullptr) {
      if (evaluation.ok) {
        std::fprintf(progress_, "calibrate: %4d %-7s objective %.6e  best %.6e  %s\n", entry.evaluation,
                     phase.c_str(), entry.objective, entry.bestSoFar,
                     describePoint(parameters, evaluation.parameters).c_str());
      } else {
        std::fprintf(progress_, "calibrate: %4d %-7s FAILED (penalty %.3g): %s  [%s]\n", entry.evaluation,
                     phase.c_str(), entry.objective, evaluation.message.c_str(),
                     describePoint(parameters, evaluation.parameters).c_str());
      }
      std::fflush(progress_);
    }
  };

  std::vector<double> x0;
  std::vector<double> u0;
  for (const auto &p : parameters) {
    x0.push_back(p.initial);
    u0.push_back(p.toUnit(p.initial));
  }
  result.initial = objective_.evaluate(x0, runner);
  if (!result.initial.ok && result.initial.badInput) {
    // A path this file overrides that the model refuses is reported where this file names it:
    // a key the model does not have at the path (a typo), a value it refuses at the initial value.
    const std::string &message = result.initial.message;
    for (const auto &source : spec_.pathSources) {
      if (message.find("key '" + source.path + "'") != std::string::npos) {
        const bool unknown = message.find("no such key") != std::string::npos;
        std::string key = source.key;
        if (!unknown && key.size() > 5 && key.compare(key.size() - 5, 5, ".path") == 0) {
          key.replace(key.size() - 5, 5, ".initial");
        }
        throw InputError(spec_.file, source.line, key,
                         "the model rejects its input at the initial parameters (" +
                             std::string(unknown ? "no such key" : "the value of") + " '" + source.path +
                             "'): " + message);
      }
    }
    throw InputError(spec_.file, 0, "model",
                     "the model rejects its input at the initial parameters: " + result.initial.message);
  }
  record(result.initial, "initial");
  if (!result.initial.ok && progress_ != nullptr) {
    std::fprintf(progress_,
                 "calibrate: warning: the initial point failed; the search goes on with a penalty\n");
  }

  const Optimizer optimizer(spec_.optimizer);
  const Optimizer::Function f = [&](std::span<const double> unit, const std::string &phase) {
    if (std::equal(unit.begin(), unit.end(), u0.begin(), u0.end())) {
      return result.initial.objective; // local methods start by evaluating the start point
    }
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = parameters[i].fromUnit(unit[i]);
    }
    const Evaluation evaluation = objective_.evaluate(x, runner);
    record(evaluation, phase);
    return evaluation.objective;
  };
  result.optimizer = optimizer.minimize(f, u0);
  if (progress_ != nullptr) {
    std::fprintf(progress_, "calibrate: optimiser stopped: %s\n", result.optimizer.stopReason.c_str());
  }

  if (result.best.ok) {
    if (progress_ != nullptr) {
      std::fprintf(progress_, "calibrate: sensitivity at the optimum (up to %zu runs on %d jobs)\n",
                   2 * n * objective_.runs().size(), spec_.jobs);
    }
    result.sensitivity = Sensitivity::atOptimum(objective_, runner, result.best.parameters,
                                                result.best.residuals, spec_.sensitivityStep);
    result.modelRuns += result.sensitivity.runs;
  } else {
    result.sensitivity.message = "no successful evaluation";
  }
  result.seconds = elapsed();
  return result;
}

void Calibration::writeOutputs(const CalibrationResult &result, const std::string &directory) const {
  const fs::path dir(directory);
  fs::create_directories(dir);
  const auto &parameters = objective_.parameters();
  const Evaluation &best = result.best.ok ? result.best : result.initial;

  {
    YAML::Node model;
    try {
      model = YAML::LoadFile(spec_.modelPath);
    } catch (const YAML::Exception &) {
      model = YAML::Node(YAML::NodeType::Map);
    }
    YAML::Node nested(YAML::NodeType::Map);
    std::string setArgs;
    for (std::size_t i = 0; i < parameters.size(); ++i) {
      addNested(nested, model, parameters[i].path, best.parameters[i]);
      setArgs += " --set " + parameters[i].path + "=" + num(best.parameters[i]);
    }
    YAML::Emitter emitter;
    emitter.SetDoublePrecision(10);
    emitter << nested;
    auto out = openOutput(dir / "best.yaml");
    out << "# Fitted by `blastfdem calibrate " << spec_.file << "`: objective " << num(best.objective)
        << (result.best.ok ? "" : " (no successful evaluation: the initial values)") << ".\n"
        << "# Model: " << spec_.modelPath << ". Paste these values over the model's, or run it with\n"
        << "#  " << setArgs << "\n"
        << emitter.c_str() << "\n";
  }
  {
    auto out = openOutput(dir / "history.csv");
    out << "evaluation,phase";
    for (const auto &p : parameters) {
      out << "," << csvField(p.path);
    }
    out << ",objective,best_so_far,status,seconds\n";
    for (const auto &entry : result.history) {
      out << entry.evaluation << "," << entry.phase;
      for (const double v : entry.parameters) {
        out << "," << num(v);
      }
      out << "," << num(entry.objective) << "," << num(entry.bestSoFar) << "," << (entry.ok ? "ok" : "failed")
          << "," << num(entry.seconds) << "\n";
    }
  }
  {
    auto out = openOutput(dir / "curves.csv");
    out << "target,variable,entry,units,time [s],reference,initial,fitted\n";
    for (const auto &curve : objective_.curves()) {
      std::vector<double> initial;
      std::vector<double> fitted;
      if (result.initial.ok) {
        initial = curve.modelAtReference(result.initial.runs[objective_.baseRun()]);
      }
      if (best.ok) {
        fitted = curve.modelAtReference(best.runs[objective_.baseRun()]);
      }
      for (std::size_t i = 0; i < curve.times().size(); ++i) {
        out << csvField(curve.name()) << "," << csvField(curve.key().variable) << ","
            << csvField(curve.key().entry) << "," << csvField(curve.units()) << "," << num(curve.times()[i])
            << "," << num(curve.values()[i]) << "," << (initial.empty() ? "" : num(initial[i])) << ","
            << (fitted.empty() ? "" : num(fitted[i])) << "\n";
      }
    }
  }
  {
    auto out = openOutput(dir / "scalars.csv");
    out << "target,case,statistic,variable,entry,units,reference,initial,fitted\n";
    for (std::size_t s = 0; s < objective_.scalars().size(); ++s) {
      const auto &scalar = objective_.scalars()[s];
      for (std::size_t c = 0; c < scalar.cases().size(); ++c) {
        const std::size_t run = objective_.caseRun(s, c);
        out << csvField(scalar.name()) << "," << csvField(scalar.cases()[c].name) << ","
            << ScalarTarget::statisticName(scalar.statistic()) << "," << csvField(scalar.key().variable)
            << "," << csvField(scalar.key().entry) << ","
            << csvField(best.ok ? best.runs[run].at(scalar.key()).units : std::string()) << ","
            << num(scalar.cases()[c].value) << ","
            << (result.initial.ok ? num(scalar.measure(result.initial.runs[run])) : "") << ","
            << (best.ok ? num(scalar.measure(best.runs[run])) : "") << "\n";
      }
    }
  }
  const SensitivityResult &sens = result.sensitivity;
  {
    auto out = openOutput(dir / "sensitivity.csv");
    out << "parameter,value,standard_error,relative_standard_error";
    for (const auto &p : parameters) {
      out << ",correlation " << csvField(p.path);
    }
    out << "\n";
    for (std::size_t i = 0; i < parameters.size(); ++i) {
      out << csvField(parameters[i].path) << "," << num(best.parameters[i]);
      if (sens.ok) {
        const double se = sens.standardErrors[i];
        out << "," << num(se) << ","
            << (best.parameters[i] != 0.0 ? num(se / std::fabs(best.parameters[i])) : "");
        for (std::size_t j = 0; j < parameters.size(); ++j) {
          out << "," << num(sens.correlation(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
        }
      } else {
        out << ",,";
        for (std::size_t j = 0; j < parameters.size(); ++j) {
          out << ",";
        }
      }
      out << "\n";
    }
  }
  {
    auto out = openOutput(dir / "report.md");
    out << "# Calibration report\n\n"
        << "- calibration file: `" << spec_.file << "`\n"
        << "- model: `" << spec_.modelPath << "`\n"
        << "- algorithm: " << Optimizer::name(spec_.optimizer.algorithm)
        << (Optimizer::isGlobal(spec_.optimizer.algorithm) ? " + BOBYQA polish" : "")
        << "; stopped: " << result.optimizer.stopReason << "\n"
        << "- evaluations: " << result.history.size() << " (" << result.modelRuns << " model runs, "
        << objective_.runs().size() << " per evaluation) in " << brief(result.seconds)
        << " s: " << brief(result.evaluationsPerSecond()) << " evaluations/s with " << spec_.jobs << " jobs"
        << (spec_.optimizer.islands > 1 ? " and " + std::to_string(spec_.optimizer.islands) + " islands" : "")
        << "\n"
        << "- objective: initial " << num(result.initial.objective) << ", best " << num(best.objective)
        << (best.ok ? "" : " (no successful evaluation)") << "\n\n"
        << "## Parameters\n\n| parameter | initial | fitted | standard error | bounds | scale |\n"
        << "|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < parameters.size(); ++i) {
      const auto &p = parameters[i];
      out << "| `" << p.path << "` | " << num(p.initial) << " | " << num(best.parameters[i]) << " | "
          << (sens.ok ? num(sens.standardErrors[i]) : "n/a") << " | [" << num(p.lower) << ", " << num(p.upper)
          << "] | " << (p.scale == Scale::Log ? "log" : "linear") << " |\n";
    }
    out << "\n## Sensitivity at the optimum\n\n";
    if (sens.ok) {
      out << "Finite-difference Jacobian of the residuals (unit step " << num(spec_.sensitivityStep)
          << " of each parameter's range), s^2 = " << num(sens.residualVariance) << " with "
          << sens.degreesOfFreedom << " degrees of freedom; covariance s^2 (J^T J)^-1.\n\n";
      out << "Correlation matrix:\n\n|  |";
      for (const auto &p : parameters) {
        out << " `" << p.path << "` |";
      }
      out << "\n|---|";
      for (std::size_t j = 0; j < parameters.size(); ++j) {
        out << "---|";
      }
      out << "\n";
      for (std::size_t i = 0; i < parameters.size(); ++i) {
        out << "| `" << parameters[i].path << "` |";
        for (std::size_t j = 0; j < parameters.size(); ++j) {
          out << " " << num(sens.correlation(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)))
              << " |";
        }
        out << "\n";
      }
    }
    if (!sens.message.empty()) {
      out << "\nNote: " << sens.message << "\n";
    }
    out << "\n## Targets\n\n| target | kind | points | RMS misfit / scale, initial | fitted "
           "|\n|---|---|---|---|---|\n";
    std::size_t offset = 0;
    auto rms = [](const Evaluation &e, std::size_t from, std::size_t count, double factor) -> std::string {
      if (!e.ok) {
        return "failed";
      }
      double sum = 0.0;
      for (std::size_t k = from; k < from + count; ++k) {
        sum += e.residuals[k] * e.residuals[k];
      }
      return num(std::sqrt(sum) * factor);
    };
    for (const auto &curve : objective_.curves()) {
      const std::size_t count = curve.residualCount();
      // Residuals carry sqrt(weight/N)/scale: undo the weight to show the RMS relative misfit.
      const double factor = 1.0 / std::sqrt(curve.weight());
      out << "| " << curve.name() << " | curve " << curve.key().text() << " | " << count << " | "
          << rms(result.initial, offset, count, factor) << " | " << rms(best, offset, count, factor)
          << " |\n";
      offset += count;
    }
    for (const auto &scalar : objective_.scalars()) {
      const std::size_t count = scalar.residualCount();
      out << "| " << scalar.name() << " | " << ScalarTarget::statisticName(scalar.statistic()) << " of "
          << scalar.key().text() << " | " << count << " | see scalars.csv | see scalars.csv |\n";
      offset += count;
    }
    if (!objective_.scalars().empty()) {
      out << "\n## Scalar targets\n\n| target | case | reference | initial | fitted | fitted - reference |\n"
          << "|---|---|---|---|---|---|\n";
      for (std::size_t s = 0; s < objective_.scalars().size(); ++s) {
        const auto &scalar = objective_.scalars()[s];
        for (std::size_t c = 0; c < scalar.cases().size(); ++c) {
          const std::size_t run = objective_.caseRun(s, c);
          const double reference = scalar.cases()[c].value;
          out << "| " << scalar.name() << " | " << scalar.cases()[c].name << " | " << num(reference) << " | "
              << (result.initial.ok ? num(scalar.measure(result.initial.runs[run])) : "failed") << " | ";
          if (best.ok) {
            const double fitted = scalar.measure(best.runs[run]);
            out << num(fitted) << " | " << num(fitted - reference) << " ("
                << num(100.0 * (fitted - reference) / std::fabs(reference)) << " %) |\n";
          } else {
            out << "failed | |\n";
          }
        }
      }
    }
  }
}

} // namespace blast::calib
