#pragma once
// A network's time series in a history file (the variables are listed in README.md, "Output
// files"): per chamber, per conduit, per body, and the mass and energy balance. It defines its
// series in a writer that others may share (a coupled run adds the solid's), and writes them
// into the record the owner began.
#include "blast/gas/ChamberNetwork.h"
#include "blast/io/HistoryFile.h"

#include <span>
#include <string>
#include <vector>

namespace blast::gas {

class GasHistory {
public:
  // Defines the series (the writer must be in its definition phase) and the global attributes
  // flow_mode and eos.
  GasHistory(io::HistoryWriter &writer, const ChamberNetwork &network);
  // Writes every series for the record at time t (begun by the writer's owner).
  void write(double t, std::span<const double> y);

private:
  const ChamberNetwork &network_;
  io::HistoryWriter &writer_;
  int pressure_, density_, temperature_, mass_, energy_, volume_;
  int massFlow_ = -1, machIn_ = -1, machOut_ = -1, choked_ = -1;
  int position_ = -1, velocity_ = -1, kinetic_ = -1;
  int massDetonated_, massVented_, massAdded_, energyDetonated_, energyVented_, energyAdded_, work_, gasMass_,
      gasEnergy_, massError_, energyError_;
  // Chambers, conduits and bodies as defined in the file: a network grown later records its
  // first items per item (its balance covers all).
  std::size_t chambers_ = 0, conduits_ = 0, bodies_ = 0;
  std::vector<ChamberState> chamberStates_;
  std::vector<ConduitFlow> conduitFlows_;
  std::vector<double> column_;
};

} // namespace blast::gas
