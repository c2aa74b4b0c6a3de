#include "blast/calib/Objective.h"

#include "blast/core/Error.h"
#include "blast/core/NumberText.h"

#include <algorithm>
#include <cmath>

namespace blast::calib {

Objective::Objective(std::vector<Parameter> parameters, std::vector<CurveTarget> curves,
                     std::vector<ScalarTarget> scalars, double failurePenalty, Overrides fixed)
    : parameters_(std::move(parameters)), curves_(std::move(curves)), scalars_(std::move(scalars)),
      failurePenalty_(failurePenalty), fixed_(std::move(fixed)) {
  // Identical case overrides share one run; the base run (no overrides) serves the curves.
  auto runFor = [this](const Overrides &overrides) {
    const auto found = std::find(runCases_.begin(), runCases_.end(), overrides);
    if (found != runCases_.end()) {
      return static_cast<std::size_t>(found - runCases_.begin());
    }
    runCases_.push_back(overrides);
    runWanted_.emplace_back();
    return runCases_.size() - 1;
  };
  auto want = [this](std::size_t run, const SeriesKey &key) {
    auto &keys = runWanted_[run];
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      keys.push_back(key);
    }
  };
  if (!curves_.empty()) {
    baseRun_ = runFor({});
    for (const auto &curve : curves_) {
      want(baseRun_, curve.key());
    }
  }
  for (const auto &scalar : scalars_) {
    auto &indices = caseRuns_.emplace_back();
    for (const auto &c : scalar.cases()) {
      indices.push_back(runFor(c.overrides));
      want(indices.back(), scalar.key());
    }
  }
  if (runCases_.empty()) {
    throw Error("a calibration needs at least one target");
  }
}

std::size_t Objective::residualCount() const {
  std::size_t count = 0;
  for (const auto &curve : curves_) {
    count += curve.residualCount();
  }
  for (const auto &scalar : scalars_) {
    count += scalar.residualCount();
  }
  return count;
}

std::size_t Objective::caseRun(std::size_t scalar, std::size_t caseIndex) const {
  return caseRuns_.at(scalar).at(caseIndex);
}

std::vector<RunRequest> Objective::requests(std::span<const double> x) const {
  Overrides fitted = fixed_;
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    fitted.emplace_back(parameters_[i].path, x[i]);
  }
  std::vector<RunRequest> out;
  for (std::size_t r = 0; r < runCases_.size(); ++r) {
    RunRequest request;
    request.overrides = fitted;
    request.overrides.insert(request.overrides.end(), runCases_[r].begin(), runCases_[r].end());
    request.wanted = runWanted_[r];
    out.push_back(std::move(request));
  }
  return out;
}

Evaluation Objective::failed(std::span<const double> x, std::string message, bool badInput) const {
  Evaluation evaluation;
  evaluation.parameters.assign(x.begin(), x.end());
  evaluation.ok = false;
  evaluation.badInput = badInput;
  evaluation.message = std::move(message);
  evaluation.objective = failurePenalty_;
  // Residuals whose squares sum to the penalty, so that a failed point never looks good.
  const std::size_t m = residualCount();
  evaluation.residuals.assign(m,
                              std::sqrt(failurePenalty_ / static_cast<double>(std::max<std::size_t>(m, 1))));
  return evaluation;
}

Evaluation Objective::assess(std::span<const double> x, std::vector<RunResult> results) const {
  if (results.size() != runCases_.size()) {
    throw Error("internal: wrong number of run results");
  }
  for (std::size_t r = 0; r < results.size(); ++r) {
    if (results[r].status != RunStatus::Ok) {
      std::string which = "run";
      for (const auto &[path, value] : runCases_[r]) {
        which += " " + path + "=" + numberText(value);
      }
      return failed(x, which + ": " + results[r].message, results[r].status == RunStatus::BadInput);
    }
  }
  Evaluation evaluation;
  evaluation.parameters.assign(x.begin(), x.end());
  try {
    for (const auto &curve : curves_) {
      curve.appendResiduals(results[baseRun_].output, evaluation.residuals);
    }
    for (std::size_t s = 0; s < scalars_.size(); ++s) {
      for (std::size_t c = 0; c < scalars_[s].cases().size(); ++c) {
        evaluation.residuals.push_back(scalars_[s].residual(c, results[caseRuns_[s][c]].output));
      }
    }
  } catch (const InputError &e) {
    return failed(x, e.what(), true); // the targets do not fit the model (units): bad input, once
  } catch (const std::exception &e) {
    return failed(x, e.what(), false);
  }
  double sum = 0.0;
  for (const double r : evaluation.residuals) {
    sum += r * r;
  }
  if (!std::isfinite(sum)) {
    return failed(x, "non-finite objective", false);
  }
  evaluation.ok = true;
  evaluation.objective = sum;
  for (auto &result : results) {
    evaluation.runs.push_back(std::move(result.output));
  }
  return evaluation;
}

Evaluation Objective::evaluate(std::span<const double> x, const ParallelRunner &runner) const {
  return assess(x, runner.run(requests(x)));
}

} // namespace blast::calib
