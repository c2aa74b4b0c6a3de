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

ConduitAtlas::Cell ConduitAtlas::cellOf(double frictionParameter, double areaRatio) const {
  const double x = std::log(frictionParameter) / logStep_;
  const double y = std::log(areaRatio) / logStep_;
  const double i0 = std::floor(x);
  const double j0 = std::floor(y);
  const double tx = x - i0;
  const double ty = y - j0;
  const auto i = static_cast<std::int64_t>(i0);
  const auto j = static_cast<std::int64_t>(j0);
  return {{&node(i, j), &node(i + 1, j), &node(i, j + 1), &node(i + 1, j + 1)},
          {(1.0 - tx) * (1.0 - ty), tx * (1.0 - ty), (1.0 - tx) * ty, tx * ty}};
}

std::unique_ptr<ConduitCharacteristic> ConduitAtlas::characteristic(const ConduitGeometry &geometry) const {
  if (!serves(geometry)) {
    throw Error("conduit atlas: only ducts with friction and an area change, in consistent mode");
  }
  const Cell cell = cellOf(geometry.frictionParameter(), geometry.outletArea / geometry.inletArea);
  return ConduitCharacteristic::blended(geometry, cell.corner, cell.weight);
}

ConduitSolution ConduitAtlas::flux(double frictionParameter, double areaRatio,
                                   double backPressureRatio) const {
  if (!(backPressureRatio < 1.0)) {
    return ConduitSolution{};
  }
  const Cell cell = cellOf(frictionParameter, areaRatio);
  // At equal table positions u: s_k = s s_c,k / s_c with ln s_c = sum w ln s_c,k.
  std::array<double, 4> root{};
  double logRoot = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    root[k] = std::sqrt(1.0 - cell.corner[k]->choking().backPressureRatio);
    logRoot += cell.weight[k] * std::log(root[k]);
  }
  const double chokeRoot = std::exp(logRoot);
  const double r = std::max(backPressureRatio, 0.0);
  const double s = std::min(std::sqrt(1.0 - r), chokeRoot);
  ConduitSolution out;
  double logFlux = 0.0;
  double logRootSlope = 0.0; // d ln Phi / ds
  for (std::size_t k = 0; k < 4; ++k) {
    // Deficits below ~2e-16 are not representable in 1 - s_k^2: hold s_k at the smallest that is.
    const double sk = std::max(s * root[k] / chokeRoot, 1.5e-8);
    const ConduitSolution at = cell.corner[k]->evaluate(1.0 - sk * sk);
    logFlux += cell.weight[k] * std::log(at.massFlux);
    logRootSlope += cell.weight[k] * at.massFluxRootSlope / at.massFlux * root[k] / chokeRoot;
    out.machIn += cell.weight[k] * at.machIn;
    out.machOut += cell.weight[k] * at.machOut;
  }
  out.massFlux = std::exp(logFlux);
  out.choked = std::sqrt(1.0 - r) >= chokeRoot;
  out.massFluxRootSlope = out.choked ? 0.0 : out.massFlux * logRootSlope;
  out.massFluxSlope = out.choked ? 0.0 : -out.massFluxRootSlope / (2.0 * s);
  out.exitPressureRatio = out.choked ? 1.0 - chokeRoot * chokeRoot : r;
  return out;
}

} // namespace blast::gas
