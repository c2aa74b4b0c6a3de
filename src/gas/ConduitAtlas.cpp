#include "blast/gas/ConduitAtlas.h"

#include "blast/core/Error.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace blast::gas {
namespace {

// ln(fL/D) and ln(A_out/A_in) of the ducts served: fL/D in [1e-6, 1e12], area ratios in [1e-6, 1e6].
constexpr double logLimit = 28.0;

std::int64_t keyOf(std::int64_t i, std::int64_t j) {
  return (i + (1 << 20)) * (std::int64_t{1} << 24) + (j + (1 << 20));
}

} // namespace

ConduitAtlas::ConduitAtlas(double gamma, FlowMode mode, double logStep)
    : gamma_(gamma), mode_(mode), logStep_(logStep) {
  if (!(logStep > 0.0 && logStep <= 1.0)) {
    throw Error("conduit atlas: grid step must be in (0, 1]");
  }
}

bool ConduitAtlas::serves(const ConduitGeometry &geometry) const {
  if (mode_ != FlowMode::consistent || geometry.closed()) {
    return false;
  }
  const double fld = geometry.frictionParameter();
  const double ratio = geometry.outletArea / geometry.inletArea;
  return fld > 0.0 && std::abs(std::log(fld)) < logLimit && std::abs(ratio - 1.0) > 1e-12 &&
         std::abs(std::log(ratio)) < logLimit;
}

const ConduitCharacteristic &ConduitAtlas::node(std::int64_t i, std::int64_t j) const {
  auto &slot = nodes_[keyOf(i, j)];
  if (!slot) {
    // The dimensionless duct: A_in = 1, L = D = 1, f = fL/D.
    const ConduitGeometry unit{1.0, std::exp(static_cast<double>(j) * logStep_), 1.0, 1.0,
                               std::exp(static_cast<double>(i) * logStep_)};
    slot = std::make_unique<ConduitCharacteristic>(unit, gamma_, mode_);
  }
  return *slot;
}

std::unique_ptr<ConduitCharacteristic> ConduitAtlas::characteristic(const ConduitGeometry &geometry) const {
  if (!serves(geometry)) {
    throw Error("conduit atlas: only ducts with friction and an area change, in consistent mode");
  }
  const double x = std::log(geometry.frictionParameter()) / logStep_;
  const double y = std::log(geometry.outletArea / geometry.inletArea) / logStep_;
  const double i0 = std::floor(x);
  const double j0 = std::floor(y);
  const double tx = x - i0;
  const double ty = y - j0;
  const auto i = static_cast<std::int64_t>(i0);
  const auto j = static_cast<std::int64_t>(j0);
  const std::array<const ConduitCharacteristic *, 4> corner = {&node(i, j), &node(i + 1, j), &node(i, j + 1),
                                                               &node(i + 1, j + 1)};
  const std::array<double, 4> weight = {(1.0 - tx) * (1.0 - ty), tx * (1.0 - ty), (1.0 - tx) * ty, tx * ty};
  return ConduitCharacteristic::blended(geometry, corner, weight);
}

} // namespace blast::gas
