#pragma once
// A gas network's part of a restart file (io::RestartWriter): the integrator's checkpoint and the
// network's dynamic state under entries named "<prefix>.*", and the way back.
#include "blast/gas/ChamberNetwork.h"
#include "blast/gas/NetworkIntegrator.h"
#include "blast/io/RestartFile.h"

#include <memory>
#include <string>

namespace blast::gas {

// Only right after integrator.restartMethod() (NetworkIntegrator::checkpoint).
void saveGasState(io::RestartWriter &out, const std::string &prefix, const ChamberNetwork &network,
                  const NetworkIntegrator &integrator);

// Restores the network's dynamic state and returns an integrator that goes on from the checkpoint.
// `network` must be built as the checkpointed one was (else InputError naming the entry).
[[nodiscard]] std::unique_ptr<NetworkIntegrator> resumeGasState(const io::RestartReader &in,
                                                                const std::string &prefix,
                                                                ChamberNetwork &network,
                                                                const IntegratorOptions &options);

} // namespace blast::gas
