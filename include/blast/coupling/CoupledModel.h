#pragma once
// A coupled model read from a model file: the gas network (the gas model's keys), the solid
// (`solid:`) and the `coupling:` block that joins them (keys, units and ranges in README.md,
// "Coupled model file"). Bad input throws InputError naming file, line and key.
#include "blast/coupling/CoupledSimulation.h"
#include "blast/io/InputNode.h"

#include <memory>
#include <string>

namespace blast::coupling {

struct CoupledModel {
  std::string title;
  std::unique_ptr<CoupledSimulation> simulation;
  double endTime = 0.0;          // s
  double outputInterval = 0.0;   // s between history records
  double snapshotInterval = 0.0; // s between VTU snapshots
};

// Reads the whole model; does not call checkUnknownKeys() (the caller does).
CoupledModel loadCoupledModel(const io::InputNode &root);

// The effective zone of a `effective_zone:` block (one of `circle`, `rectangle`, `polygon`).
EffectiveZone readEffectiveZone(const io::InputNode &zone);

} // namespace blast::coupling
