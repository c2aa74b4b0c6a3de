#include "blast/calib/CalibrationSpec.h"

#include "ModelPath.h"
#include "blast/calib/CsvTable.h"
#include "blast/core/Error.h"
#include "blast/io/InputNode.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

namespace blast::calib {
namespace {
namespace fs = std::filesystem;
using io::InputNode;

std::string show(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string resolveRelative(const fs::path &base, const std::string &path) {
  const fs::path p(path);
  return p.is_absolute() ? p.string() : (base / p).lexically_normal().string();
}

// The numeric value at a model path, or an InputError at `key` of `node` naming what exists.
double modelValue(const YAML::Node &model, const std::string &modelFile, const InputNode &node,
                  const std::string &key, const std::string &path) {
  std::string problem;
  const YAML::Node value = ModelPath::resolve(model, path, problem);
  if (!value.IsDefined()) {
    node.fail(key, "unknown parameter path '" + path + "' in model " + modelFile + ": " + problem);
  }
  try {
    return std::stod(value.Scalar());
  } catch (const std::exception &) {
    node.fail(key, "model path '" + path + "' holds '" + value.Scalar() + "', not a number");
  }
}

std::pair<double, double> readWindow(const InputNode &node) {
  if (!node.has("window")) {
    return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  }
  const auto window = node.numbers("window", Range::any(), "s");
  if (window.size() != 2 || !(window[1] > window[0])) {
    node.fail("window", "expected [t0, t1] with t1 > t0 [s]");
  }
  return {window[0], window[1]};
}

SeriesKey readKey(const InputNode &node) {
  SeriesKey key;
  key.variable = node.text("variable");
  key.entry = node.text("entry", "");
  return key;
}

Parameter readParameter(const InputNode &node, const YAML::Node &model, const std::string &modelFile) {
  Parameter p;
  p.path = node.text("path");
  // A key the model leaves at its default can be fitted from a stated initial value; whether the
  // model knows it, its first run says (exit 2 stops the calibration with the model's message).
  const bool leftOut = ModelPath::leftOut(model, p.path);
  if (leftOut && !node.has("initial")) {
    node.fail("path",
              "the model leaves '" + p.path + "' at its default; give the parameter an initial value");
  }
  const double current = leftOut ? 0.0 : modelValue(model, modelFile, node, "path", p.path);
  p.scale = node.choice("scale", "linear", {"linear", "log"}) == "log" ? Scale::Log : Scale::Linear;
  p.lower = node.number("lower", Range::any(), "unit of " + p.path);
  p.upper = node.number("upper", Range::above(p.lower), "unit of " + p.path);
  if (p.scale == Scale::Log && !(p.lower > 0.0)) {
    node.fail("lower", "log scale needs a positive lower bound; value " + show(p.lower) +
                           " is out of range; allowed (0, inf)");
  }
  if (node.has("initial")) {
    p.initial = node.number("initial", Range::closed(p.lower, p.upper), "unit of " + p.path);
  } else {
    if (current < p.lower || current > p.upper) {
      node.fail("path", "no initial value given, and the model's value " + show(current) +
                            " lies outside the bounds [" + show(p.lower) + ", " + show(p.upper) + "]");
    }
    p.initial = current;
  }
  return p;
}

CurveTarget readCurve(const InputNode &node, const std::string &name, const fs::path &base) {
  const std::string csvPath = resolveRelative(base, node.text("csv"));
  CsvTable table;
  try {
    table = CsvTable::load(csvPath);
  } catch (const Error &e) {
    node.fail("csv", e.what());
  }
  std::string columns;
  for (const auto &header : table.headers()) {
    columns += (columns.empty() ? "" : ", ") + std::string("'") + header + "'";
  }
  const std::string timeName = node.text("time_column", "time");
  const std::string valueName = node.text("value_column");
  const int timeColumn = table.find(timeName);
  if (timeColumn < 0) {
    node.fail("time_column", "no column '" + timeName + "' in " + csvPath + " (columns: " + columns + ")");
  }
  const int valueColumn = table.find(valueName);
  if (valueColumn < 0) {
    node.fail("value_column", "no column '" + valueName + "' in " + csvPath + " (columns: " + columns + ")");
  }
  // Units are stated, so that a curve in kPa cannot be fitted to a series in Pa unnoticed.
  for (const int column : {timeColumn, valueColumn}) {
    if (table.unit(column).empty()) {
      node.fail(column == timeColumn ? "time_column" : "value_column",
                "the column '" + table.headers()[static_cast<std::size_t>(column)] + "' of " + csvPath +
                    " has no unit; write it in brackets, e.g. 'time [s]', 'pressure [Pa]'");
    }
  }
  if (table.unit(timeColumn) != "s") {
    node.fail("time_column", "the time column of " + csvPath + " is in [" + table.unit(timeColumn) +
                                 "]; it must be in seconds [s]");
  }
  const SeriesKey key = readKey(node);
  const auto [t0, t1] = readWindow(node);
  const double weight = node.number("weight", 1.0, Range::positive(), "1");
  // Left out: the largest |reference| in the window (0 stands for that below); given: > 0.
  const double scale =
      node.has("scale") ? node.number("scale", Range::positive(), table.unit(valueColumn)) : 0.0;
  try {
    return CurveTarget(name, key, table.column(timeColumn), table.column(valueColumn), weight, t0, t1, scale,
                       table.unit(valueColumn));
  } catch (const Error &e) {
    node.fail("csv", e.what());
  }
}

ScalarTarget readScalar(const InputNode &node, const std::string &name, const YAML::Node &model,
                        const std::string &modelFile, const std::vector<Parameter> &parameters) {
  const Statistic statistic =
      ScalarTarget::parseStatistic(node.choice("statistic", {"max", "min", "final", "integral"}));
  const SeriesKey key = readKey(node);
  const auto [t0, t1] = readWindow(node);
  const double weight = node.number("weight", 1.0, Range::positive(), "1");
  const double scale =
      node.has("scale") ? node.number("scale", Range::positive(), "unit of " + key.variable) : 0.0;
  std::vector<ScalarCase> cases;
  if (node.has("cases")) {
    if (node.has("value")) {
      node.fail("value", "give either one value or cases (each with its own value), not both");
    }
    const auto list = node.list("cases");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const InputNode &item = list[i];
      ScalarCase c;
      c.name = item.text("name", "case " + std::to_string(i + 1));
      c.value = item.number("value", Range::any(), "unit of " + key.variable);
      if (const auto set = item.optionalChild("set")) {
        for (const auto &path : set->keys()) {
          if (!ModelPath::leftOut(model, path)) {
            (void)modelValue(model, modelFile, *set, path, path);
          }
          const bool fitted = std::any_of(parameters.begin(), parameters.end(),
                                          [&](const Parameter &p) { return p.path == path; });
          if (fitted) {
            set->fail(path, "this path is a fitted parameter; a case cannot also set it");
          }
          c.overrides.emplace_back(path, set->number(path, Range::any(), "unit of " + path));
        }
      }
      cases.push_back(std::move(c));
    }
  } else {
    ScalarCase c;
    c.name = name;
    c.value = node.number("value", Range::any(), "unit of " + key.variable);
    cases.push_back(std::move(c));
  }
  try {
    return ScalarTarget(name, key, statistic, std::move(cases), weight, t0, t1, scale);
  } catch (const Error &e) {
    node.fail("", e.what());
  }
}
} // namespace

CalibrationSpec CalibrationSpec::load(const std::string &path) {
  const InputNode root = InputNode::loadFile(path);
  CalibrationSpec spec;
  spec.file = path;
  const fs::path base = fs::path(path).parent_path();
  spec.modelPath = resolveRelative(base, root.text("model"));
  YAML::Node model;
  try {
    model = YAML::LoadFile(spec.modelPath);
  } catch (const YAML::BadFile &) {
    root.fail("model", "cannot open the model file " + spec.modelPath);
  } catch (const YAML::Exception &e) {
    root.fail("model", "the model file " + spec.modelPath + " is not valid YAML: " + e.msg);
  }

  const auto parameterNodes = root.list("parameters");
  if (parameterNodes.empty()) {
    root.fail("parameters", "give at least one parameter to fit");
  }
  for (const auto &node : parameterNodes) {
    Parameter p = readParameter(node, model, spec.modelPath);
    spec.pathSources.push_back(
        {p.path, "parameters[" + std::to_string(spec.parameters.size()) + "].path", node.line()});
    for (const auto &other : spec.parameters) {
      if (other.path == p.path) {
        node.fail("path", "parameter '" + p.path + "' is listed twice");
      }
    }
    spec.parameters.push_back(std::move(p));
  }

  if (const auto set = root.optionalChild("set")) {
    for (const auto &key : set->keys()) {
      if (!ModelPath::leftOut(model, key)) {
        (void)modelValue(model, spec.modelPath, *set, key, key);
      }
      const bool fitted = std::any_of(spec.parameters.begin(), spec.parameters.end(),
                                      [&](const Parameter &p) { return p.path == key; });
      if (fitted) {
        set->fail(key, "this path is a fitted parameter; it cannot also be set");
      }
      spec.fixed.emplace_back(key, set->number(key, Range::any(), "unit of " + key));
      spec.pathSources.push_back({key, "set." + key, set->line()});
    }
  }

  const auto targetNodes = root.list("targets");
  if (targetNodes.empty()) {
    root.fail("targets", "give at least one target");
  }
  for (std::size_t i = 0; i < targetNodes.size(); ++i) {
    const InputNode &node = targetNodes[i];
    const std::string name = node.text("name", "target " + std::to_string(i + 1));
    const bool curve = node.has("csv");
    const bool scalar = node.has("statistic");
    if (curve == scalar) {
      node.fail("", "a target needs either 'csv' (a reference curve) or 'statistic' (a scalar), not " +
                        std::string(curve ? "both" : "neither"));
    }
    if (curve) {
      spec.curves.push_back(readCurve(node, name, base));
    } else {
      spec.scalars.push_back(readScalar(node, name, model, spec.modelPath, spec.parameters));
    }
  }

  spec.optimizer.algorithm = Optimizer::parse(root.choice("algorithm", "bobyqa", Optimizer::names()));
  spec.optimizer.maxEvaluations =
      static_cast<int>(root.integer("max_evaluations", 200, Range::closed(1, 1e7)));
  spec.optimizer.relativeTolerance = root.number("relative_tolerance", 1e-6, Range::closed(0.0, 1.0), "1");
  spec.optimizer.maxSeconds = root.number("max_seconds", 0.0, Range::nonNegative(), "s");
  spec.optimizer.polishShare = root.number("polish_share", 0.3, Range::open(0.0, 1.0), "1");
  spec.optimizer.seed = static_cast<unsigned>(root.integer("seed", 20260101, Range::closed(0, 4294967295.0)));
  spec.optimizer.islands = static_cast<int>(root.integer("islands", 1, Range::closed(1, 64)));
  if (spec.optimizer.islands > 1 && !Optimizer::isGlobal(spec.optimizer.algorithm)) {
    root.fail("islands", "islands split a global search (direct-l, crs2, isres); a local algorithm has one");
  }
  spec.jobs = static_cast<int>(root.integer("jobs", 2, Range::closed(1, 1024)));
  spec.failurePenalty = root.number("failure_penalty", 1e6, Range::positive(), "1");
  // A run that hangs must not hold the search: by default no run outlasts the search's own budget.
  spec.maxRunSeconds = root.number("max_run_seconds", spec.optimizer.maxSeconds, Range::nonNegative(), "s");
  spec.sensitivityStep = root.number("sensitivity_step", 1e-3, Range::open(0.0, 0.5), "1");
  root.checkUnknownKeys();
  return spec;
}

} // namespace blast::calib
