#pragma once
// `blastfdem run` of a model whose root has a `solid:` key (see models/solid/example3-block.yaml
// for every key with its unit): builds the mesh and the SolidModel, runs it to solver.end_time,
// writes OUT/history.nc (energies, balance, cracks, fragments) and OUT/mesh/*.vtu + OUT/mesh.pvd
// every output.snapshot_interval.
#include "blast/io/InputNode.h"
#include "blast/io/RunCheckpoint.h"
#include "blast/solid/SolidModel.h"

#include <memory>
#include <string>

namespace blast::solid {

struct SolidRunOptions {
  std::string outputDirectory;
  bool quiet = false;               // no progress on stderr
  bool checkOnly = false;           // read, build and check the model; run nothing, write nothing
  io::CheckpointOptions checkpoint; // restart files (--checkpoint-every, --restart)
};

// Parses the model (root InputNode, keys under `solid:` plus the shared `solver`/`output` keys),
// runs it, writes OUT/history.nc (netCDF, via io::HistoryWriter) and OUT/mesh/*.vtu + OUT/mesh.pvd.
// Returns 0 on success; throws InputError for bad input, SolverError for a failed run.
int runSolidModel(const io::InputNode &root, const SolidRunOptions &options);

// The model of a `solid:` block (mesh, material, fracture, contact, boundary conditions) without
// running it; throws InputError naming file, line and key. Does not check for unknown keys.
std::unique_ptr<SolidModel> buildSolidModel(const io::InputNode &solid);

} // namespace blast::solid
