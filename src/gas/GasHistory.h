#pragma once
// Writes a network's time series to OUT/history.nc (variables listed in README.md,
// "Output files"). Private to the gas library. A record costs one evaluation of the network.
// The file's chambers, conduits and bodies are those of the network when it was created; any
// added later appear only in the totals (gas mass and energy, the balances).
#include "blast/gas/ChamberNetwork.h"
#include "blast/io/HistoryFile.h"

#include <span>
#include <string>
#include <vector>

namespace blast::gas {

class GasHistory {
public:
  GasHistory(const std::string &path, const ChamberNetwork &network, const std::string &title);
  void record(double t, std::span<const double> y);
  [[nodiscard]] std::size_t records() const { return writer_.records(); }

private:
  const ChamberNetwork &network_;
  io::HistoryWriter writer_;
  int pressure_, density_, temperature_, mass_, energy_, volume_;
  int massFlow_ = -1, machIn_ = -1, machOut_ = -1, choked_ = -1;
  int position_ = -1, velocity_ = -1, kinetic_ = -1;
  int massDetonated_, massVented_, massAdded_, energyDetonated_, energyVented_, energyAdded_, work_, gasMass_,
      gasEnergy_, massError_, energyError_;
  std::size_t chambers_ = 0, conduits_ = 0, bodies_ = 0; // as defined in the file
  std::vector<ChamberState> chamberStates_;
  std::vector<ConduitFlow> conduitFlows_;
  std::vector<double> column_;
};

} // namespace blast::gas
