#include "blast/gas/FlowTables.h"

#include "ConduitDuct.h"
#include "blast/core/Error.h"

#include <cmath>
#include <utility>
#include <vector>

namespace blast::gas {
namespace {

// A table key: the value to 30 significant bits.
double roundedKey(double value) {
  int exponent = 0;
  const double mantissa = std::frexp(value, &exponent);
  return std::ldexp(std::round(std::ldexp(mantissa, 30)), exponent - 30);
}

// Where a friction parameter fL/D lies on a grid of `step` in ln fL/D: between the nodes `lower`
// and `upper`, at `weight` from the lower (within round-off of a node: on it, weight 0).
struct FrictionCell {
  double lower = 0.0, upper = 0.0, weight = 0.0;
};
FrictionCell frictionCell(double frictionParameter, double step) {
  const double position = std::log(frictionParameter) / step;
  const double nearest = std::round(position);
  const bool onNode = std::abs(position - nearest) <= 1e-9;
  const double cell = onNode ? nearest : std::floor(position);
  return {roundedKey(std::exp(cell * step)), roundedKey(std::exp((cell + 1.0) * step)),
          onNode ? 0.0 : position - cell};
}

// The duct a shared table is built for: the dimensionless one of its key (A_in = 1, L = D = 1,
// f = fL/D), so that a table is the same whichever of the conduits sharing it asked first (a run
// resumed from a restart file builds its tables in another order).
ConduitGeometry keyDuct(double areaRatio, double frictionParameter) {
  return {1.0, areaRatio, 1.0, 1.0, frictionParameter};
}

} // namespace

FlowTables::FlowTables(std::shared_ptr<const EquationOfState> eos, FlowMode mode)
    : eos_(std::move(eos)), mode_(mode) {
  if (!eos_) {
    throw Error("ChamberNetwork needs an equation of state");
  }
}

std::shared_ptr<const ConduitCharacteristic> FlowTables::perfectGas(const ConduitGeometry &geometry,
                                                                    double gridStep) {
  (void)detail::makeDuct(geometry, eos_->gamma(), mode_); // this conduit's own checks of its geometry
  // The key to 30 significant bits, as the real-gas tables': equal geometries computed along
  // different paths differ in their last bits.
  const double ratio = roundedKey(geometry.outletArea / geometry.inletArea);
  const double friction = roundedKey(geometry.frictionParameter());
  const auto shared = [&](double frictionParameter) -> std::shared_ptr<const ConduitCharacteristic> {
    const ConduitGeometry key = keyDuct(ratio, frictionParameter);
    if (atlas_ && atlas_->serves(key)) {
      // A blend of the atlas's shared node tables, the same for the key whoever asks: kept by its
      // conduit only, since crack geometries rarely repeat (a map of them grew by one per update).
      return atlas_->characteristic(key);
    }
    auto &table = perfectGasTables_[{ratio, frictionParameter}];
    if (!table) {
      table = std::make_unique<ConduitCharacteristic>(key, eos_->gamma(), mode_);
    }
    return table;
  };
  if (!(gridStep > 0.0) || !(friction > 0.0)) {
    return shared(friction);
  }
  // A crack's: blended between the grid's nodes (as the real-gas tables), its own.
  const FrictionCell cell = frictionCell(friction, gridStep);
  auto lower = shared(cell.lower);
  if (cell.weight == 0.0) {
    return lower;
  }
  const auto upper = shared(cell.upper);
  return ConduitCharacteristic::blended(keyDuct(ratio, friction),
                                        {lower.get(), upper.get(), lower.get(), upper.get()},
                                        {1.0 - cell.weight, cell.weight, 0.0, 0.0});
}

std::shared_ptr<const RealGasCharacteristic>
FlowTables::realGas(const ConduitGeometry &geometry, const CharacteristicResolution &resolution,
                    const std::shared_ptr<const RealGasCharacteristic> &previous) {
  // The key to 30 significant bits: equal geometries computed along different paths (a grid node's
  // fL/D from exp(k h), the same from a conduit's L and D) differ in their last bits.
  const double ratio = roundedKey(geometry.outletArea / geometry.inletArea);
  const double friction = roundedKey(geometry.frictionParameter());
  const auto odeTable = [&](double frictionParameter) {
    // Tables are kept for the whole run (the grid's nodes, and conduits of equal shape, share them).
    auto &table =
        realGasTables_[{ratio, frictionParameter, resolution.nonIdealitySpacing, resolution.intervals}];
    if (!table) {
      table =
          std::make_shared<const RealGasCharacteristic>(keyDuct(ratio, frictionParameter), eos_, mode_,
                                                        resolution.nonIdealitySpacing, resolution.intervals);
    }
    return table;
  };
  if (!(resolution.gridStep > 0.0) || !(friction > 0.0)) {
    return odeTable(friction);
  }
  const FrictionCell cell = frictionCell(friction, resolution.gridStep);
  if (cell.weight == 0.0) {
    return odeTable(cell.lower);
  }
  std::vector<RealGasCharacteristic::Corner> corners;
  corners.emplace_back(odeTable(cell.lower), 1.0 - cell.weight);
  corners.emplace_back(odeTable(cell.upper), cell.weight);
  // The conduit's own: a crack whose length changes keeps no table of each length. Its last blend,
  // held by the conduit alone, takes the new weights when its cell is the same. Every blend is made
  // here, below, as a non-const object (so the cast is sound; the shared tables of the duct ODE are
  // const and no blend: reweight refuses them untouched), and a network's conduits are updated on
  // one thread (the count is exact).
  if (previous && previous.use_count() == 1 &&
      std::const_pointer_cast<RealGasCharacteristic>(previous)->reweight(keyDuct(ratio, friction), corners)) {
    return previous;
  }
  return std::make_shared<RealGasCharacteristic>(keyDuct(ratio, friction), std::move(corners));
}

void FlowTables::shareCrackCharacteristics(double logStep) {
  atlas_ = std::make_unique<ConduitAtlas>(eos_->gamma(), mode_, logStep);
  perfectGasTables_.clear();
}

} // namespace blast::gas
