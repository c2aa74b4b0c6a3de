#pragma once
// A gas-network model read from a YAML model file: the network, its EOS and the run settings.
// The model-file keys, their units, defaults and ranges are documented in README.md
// ("Model file reference"); every key is checked and bad input names file, line and key.
#include "blast/gas/ChamberNetwork.h"
#include "blast/gas/EosRegistry.h"
#include "blast/gas/NetworkIntegrator.h"
#include "blast/io/InputNode.h"

#include <memory>
#include <string>
#include <vector>

namespace blast::gas {

struct GasModel {
  std::string title;
  std::shared_ptr<const EquationOfState> eos;
  std::unique_ptr<ChamberNetwork> network;
  IntegratorOptions integrator;
  double endTime = 0.0;        // s
  double outputInterval = 0.0; // s between history records
};

// Directories searched for `eos: {set: NAME}` (file NAME.yaml): the model file's own `eos/`
// folder, then its parent's, then the installed and the source models/eos folders.
std::vector<std::string> eosSearchPath(const std::string &modelFile);

// Reads the gas part of a model (keys: title, eos, flow_mode, chambers, conduits, charges,
// bodies, solver, output). Does not call checkUnknownKeys(): the caller does, once every part
// of the file has been read. `externalEvents`: events that the caller fires (a coupled run's
// pistons), which conduits may wait on (`opens_on`) beside the network's own.
GasModel loadGasModel(const io::InputNode &root, const EosRegistry &registry,
                      const std::vector<std::string> &externalEvents = {});

} // namespace blast::gas
