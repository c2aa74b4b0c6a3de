#pragma once
// A SolidModel's time series in a history file: the energies and their balance, the cracks and
// fragments, the time step, and the volume enclosed by chosen boundaries. It defines its series in
// a writer that others may share (a coupled run adds the gas network's) and writes them into the
// record the writer's owner began.
#include "blast/io/HistoryFile.h"
#include "blast/solid/SolidModel.h"

#include <array>
#include <string>
#include <vector>

namespace blast::solid {

class SolidHistory {
public:
  // `volumeBoundaries`: closed boundaries whose enclosed volume is recorded as <name>_volume. A
  // mesh of several named regions (a gun and its bullet) adds each region's motion (RegionMotion):
  // <region>_kinetic_energy, _velocity_x, _velocity_y, _displacement_x, _displacement_y.
  // `prefix` goes before every series name (a coupled run's file says "solid_").
  SolidHistory(io::HistoryWriter &writer, const SolidModel &model, std::vector<std::string> volumeBoundaries,
               const std::string &prefix = "");
  void write(const SolidModel &model);

private:
  io::HistoryWriter &writer_;
  std::vector<std::string> volumeBoundaries_;
  int kinetic_, strain_, cohesive_, contact_, fracture_, friction_, damping_, eroded_, work_, residual_,
      relative_;
  int erodedTriangles_;
  int failed_, separated_, crackLength_, fragments_, timeStep_;
  std::vector<int> volumes_;
  std::vector<std::array<int, 5>> regionSeries_; // per region: kinetic energy, velocity, displacement
};

} // namespace blast::solid
