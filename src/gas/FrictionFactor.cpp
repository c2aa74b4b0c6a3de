#include "blast/gas/FrictionFactor.h"

#include "FlowChecks.h"

#include <cmath>

namespace blast::gas {
namespace {

// Haaland's f and d ln f / d ln Re.
FrictionFactor haaland(double reynolds, double relativeRoughness) {
  const double roughnessTerm = std::pow(relativeRoughness / 3.7, 1.11);
  const double viscousTerm = 6.9 / reynolds;
  const double sum = roughnessTerm + viscousTerm;
  const double inverseRoot = -1.8 * std::log10(sum);
  const double darcy = 1.0 / (inverseRoot * inverseRoot);
  // ln f = -2 ln(inverseRoot); d inverseRoot / d ln Re = 1.8 / ln 10 * viscousTerm / sum.
  const double logSlope = -2.0 / inverseRoot * (1.8 / std::log(10.0)) * viscousTerm / sum;
  return {darcy, logSlope};
}

} // namespace

FrictionFactor darcyFrictionFactor(double reynolds, double relativeRoughness, double laminarConstant) {
  detail::checkArgument(reynolds > 0.0 && std::isfinite(reynolds), "Reynolds number must be > 0 and finite",
                        reynolds);
  detail::checkArgument(relativeRoughness >= 0.0 && relativeRoughness < 1.0,
                        "relative roughness eps/D must be in [0, 1)", relativeRoughness);
  detail::checkArgument(laminarConstant > 0.0, "laminar friction constant must be > 0", laminarConstant);
  const FrictionFactor laminar{laminarConstant / reynolds, -1.0};
  if (reynolds <= laminarReynoldsLimit) {
    return laminar;
  }
  const FrictionFactor turbulent = haaland(reynolds, relativeRoughness);
  if (reynolds >= turbulentReynoldsLimit) {
    return turbulent;
  }
  const double span = turbulentReynoldsLimit - laminarReynoldsLimit;
  const double t = (reynolds - laminarReynoldsLimit) / span;
  const double weight = t * t * (3.0 - 2.0 * t);
  const double weightRate = 6.0 * t * (1.0 - t) / span * reynolds; // d weight / d ln Re
  const double darcy = (1.0 - weight) * laminar.darcy + weight * turbulent.darcy;
  const double rate = (1.0 - weight) * laminar.darcy * laminar.logSlope +
                      weight * turbulent.darcy * turbulent.logSlope +
                      weightRate * (turbulent.darcy - laminar.darcy);
  return {darcy, rate / darcy};
}

} // namespace blast::gas
