#pragma once
// A calibration file (YAML): the model, the parameters to fit, the targets and the
// optimiser settings. Every key is checked (file, line, key and allowed range in the
// message); see src/calib/README-calibration.md for the format.
#include "blast/calib/CurveTarget.h"
#include "blast/calib/ModelEvaluator.h"
#include "blast/calib/Optimizer.h"
#include "blast/calib/Parameter.h"
#include "blast/calib/ScalarTarget.h"

#include <string>
#include <vector>

namespace blast::calib {

struct CalibrationSpec {
  std::string file;      // the calibration file
  std::string modelPath; // resolved relative to the calibration file
  std::vector<Parameter> parameters;
  Overrides fixed; // `set:` applied to every run
  std::vector<CurveTarget> curves;
  std::vector<ScalarTarget> scalars;
  OptimizerSettings optimizer;
  int jobs = 2;                // parallel model runs (cases, sensitivity)
  double failurePenalty = 1e6; // objective of a failed evaluation
  double maxRunSeconds = 0.0;  // wall clock of one model run, past which it is killed and fails; 0: none
  double sensitivityStep = 1e-3;
  // Where the file names each model path it overrides (a parameter's `path`, a `set:` key): a
  // model that rejects such a path at the first run is reported there, not at `model`.
  struct PathSource {
    std::string path; // in the model
    std::string key;  // in this file, e.g. "parameters[1].path"
    int line = 0;
  };
  std::vector<PathSource> pathSources;

  // Throws blast::InputError for any bad key, an unknown parameter path in the model, bounds
  // that exclude the initial value, a CSV without the named column, ...
  static CalibrationSpec load(const std::string &path);
};

} // namespace blast::calib
