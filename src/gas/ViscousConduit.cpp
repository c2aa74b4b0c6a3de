#include "blast/gas/ViscousConduit.h"

#include "FlowChecks.h"

#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace blast::gas {
namespace {

// ln Phi to ~2^-44 relative of |ln Phi| (>= 0.5): Phi to ~1e-13 relative.
constexpr int rootBits = 44;
// Relative step of the friction factor for d ln Phi_c / d ln f.
constexpr double frictionStep = 1e-6;

double meanArea(const ConduitGeometry &geometry, FlowMode mode) {
  return mode == FlowMode::paper ? geometry.inletArea : 0.5 * (geometry.inletArea + geometry.outletArea);
}

} // namespace

double reynoldsScale(const ConduitGeometry &geometry, FlowMode mode, double densitySound, double viscosity) {
  detail::checkArgument(viscosity > 0.0 && std::isfinite(viscosity), "gas viscosity must be > 0 (Pa s)",
                        viscosity);
  return densitySound * geometry.hydraulicDiameter * geometry.inletArea /
         (meanArea(geometry, mode) * viscosity);
}

ViscousConduitSolution solveViscousConduit(const ConduitGeometry &geometry, double gamma,
                                           double backPressureRatio, FlowMode mode, const FrictionLaw &law,
                                           double reynoldsScale, const ConduitAtlas *atlas) {
  ViscousConduitSolution out;
  const bool viscous = law.model == FrictionModel::reynolds && geometry.length > 0.0 &&
                       geometry.hydraulicDiameter > 0.0 && !geometry.closed();
  if (!viscous || !(backPressureRatio < 1.0)) {
    out.flow = solveConduit(geometry, gamma, backPressureRatio, mode);
    out.darcyFriction = geometry.darcyFriction;
    return out;
  }
  detail::checkArgument(reynoldsScale > 0.0 && std::isfinite(reynoldsScale),
                        "conduit Reynolds scale rho0 c0 D / mu must be > 0 and finite", reynoldsScale);
  const double relativeRoughness = law.roughness / geometry.hydraulicDiameter;
  ConduitGeometry duct = geometry;
  const auto fluxAt = [&](double darcy) {
    duct.darcyFriction = darcy;
    if (atlas != nullptr && atlas->serves(duct)) {
      return atlas->flux(duct.frictionParameter(), duct.outletArea / duct.inletArea, backPressureRatio);
    }
    return solveConduit(duct, gamma, backPressureRatio, mode);
  };
  const auto residual = [&](double logFlux) {
    const double reynolds = std::exp(logFlux) * reynoldsScale;
    const double darcy = darcyFrictionFactor(reynolds, relativeRoughness, law.laminarConstant).darcy;
    return logFlux - std::log(fluxAt(darcy).massFlux);
  };
  // Without friction the flux is largest: H >= 0 there. Below, the laminar law gives H ~ ln Phi / 2:
  // stepping ln Phi down by 4 lowers H by >= 2 per step.
  double high = std::log(fluxAt(0.0).massFlux);
  double highValue = residual(high);
  double low = high;
  double lowValue = highValue;
  for (int i = 0; i < 200 && lowValue >= 0.0; ++i) {
    high = low;
    highValue = lowValue;
    low -= 4.0;
    lowValue = residual(low);
  }
  if (!(lowValue < 0.0)) {
    throw SolverError("viscous conduit: no flux bracket found");
  }
  double logFlux = high;
  if (highValue > 0.0) {
    std::uintmax_t iterations = 100;
    const auto [a, b] =
        boost::math::tools::toms748_solve(residual, low, high, lowValue, highValue,
                                          boost::math::tools::eps_tolerance<double>(rootBits), iterations);
    logFlux = 0.5 * (a + b);
  }
  out.reynolds = std::exp(logFlux) * reynoldsScale;
  const FrictionFactor friction = darcyFrictionFactor(out.reynolds, relativeRoughness, law.laminarConstant);
  out.darcyFriction = friction.darcy;
  out.flow = fluxAt(friction.darcy);
  // Implicit differentiation of H(ln Phi; r, ln Re0) = 0 with E = d ln Phi_c / d ln f (at fixed r) and
  // eta = d ln f / d ln Re: dH/d ln Phi = 1 - E eta > 0, dH/d ln Re0 = -E eta.
  const double perturbed = fluxAt(friction.darcy * (1.0 + frictionStep)).massFlux;
  const double e = std::log(perturbed / out.flow.massFlux) / std::log1p(frictionStep);
  const double gain = 1.0 / (1.0 - e * friction.logSlope);
  out.flow.massFluxSlope *= gain;
  out.flow.massFluxRootSlope *= gain;
  out.scaleLogSlope = e * friction.logSlope * gain;
  return out;
}

} // namespace blast::gas
