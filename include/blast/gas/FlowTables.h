#pragma once
// The flow tables a network's conduits share (Phi(Pb/P0) of a duct: ConduitCharacteristic for a
// perfect gas, RealGasCharacteristic for the EOS's own isentrope). Each is built once for the
// dimensionless duct of its key (A_in = 1, L = D = 1, f = fL/D), so that a table is the same
// whichever conduit asked first, and kept for the run. Keys are A2/A1 and fL/D to 30 significant
// bits (equal geometries computed along different paths differ in their last bits), and for the
// real gas also the table's resolution. A crack's fL/D lies on a grid in ln fL/D: its table blends
// the two nodes' (the blend is its own). With the crack atlas on, perfect-gas ducts the atlas serves
// take its blends.
#include "blast/gas/Conduit.h"
#include "blast/gas/ConduitAtlas.h"
#include "blast/gas/ConduitCharacteristic.h"
#include "blast/gas/ConduitGeometry.h"
#include "blast/gas/EquationOfState.h"
#include "blast/gas/RealGasCharacteristic.h"

#include <cstddef>
#include <map>
#include <memory>
#include <tuple>
#include <utility>

namespace blast::gas {

class FlowTables {
public:
  FlowTables(std::shared_ptr<const EquationOfState> eos, FlowMode mode);

  // The perfect-gas table of `geometry` (after the geometry's own checks); `gridStep` > 0 blends
  // it on the grid of that step in ln fL/D.
  [[nodiscard]] std::shared_ptr<const ConduitCharacteristic> perfectGas(const ConduitGeometry &geometry,
                                                                        double gridStep);
  // `previous`: the conduit's last table; a blend that only `previous` holds is reweighted (and
  // returned) rather than made anew.
  [[nodiscard]] std::shared_ptr<const RealGasCharacteristic>
  realGas(const ConduitGeometry &geometry, const CharacteristicResolution &resolution,
          const std::shared_ptr<const RealGasCharacteristic> &previous = {});
  // Perfect-gas ducts the atlas serves take its blends from now on; the tables kept so far go.
  void shareCrackCharacteristics(double logStep);

  [[nodiscard]] std::size_t realGasTableCount() const { return realGasTables_.size(); }

private:
  std::shared_ptr<const EquationOfState> eos_;
  FlowMode mode_;
  std::unique_ptr<ConduitAtlas> atlas_;
  // Real-gas tables by (A2/A1, fL/D, dv, intervals).
  std::map<std::tuple<double, double, double, int>, std::shared_ptr<const RealGasCharacteristic>>
      realGasTables_;
  // Perfect-gas tables by (A2/A1, fL/D): a chain of 10 000 equal conduits builds one.
  std::map<std::pair<double, double>, std::shared_ptr<const ConduitCharacteristic>> perfectGasTables_;
};

} // namespace blast::gas
