// The conduits' flow in a ChamberNetwork: each conduit's flux from its shared table (perfect gas,
// or the EOS's own isentrope for a real gas) or its Reynolds-number friction, the regularisation
// near pressure equilibrium, and the flux's derivatives for the Jacobian.
#include "ConduitDuct.h"
#include "blast/core/Error.h"
#include "blast/core/NumberText.h"
#include "blast/gas/ChamberNetwork.h"
#include "blast/gas/ViscousConduit.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace blast::gas {
namespace {

// Near pressure equilibrium the quasi-steady flux of a conduit with a constant friction factor
// grows like c sqrt(1 - Pb/P0): its slope is unbounded at Pb = P0, the ODE is not Lipschitz there
// and an implicit integrator crawls. Below this pressure-ratio deficit delta the flux is taken
// linear in (1 - Pb/P0) through the point where the two meet: a numerical regularisation, which
// changes Phi = mdot/(A rho0 c0) by at most c sqrt(delta)/4 <= sqrt(2) sqrt(delta)/4 = 7e-4
// (c <= sqrt(2/gamma) < sqrt(2)), and nothing above the threshold. Conduits whose friction follows
// the Reynolds number need none: their laminar flux is linear in the pressure difference. The
// deficit is the conduit's own (ConduitSpec::linearFlowDeficit, 4e-6 unless set).

// The flux of a conduit with Reynolds-number friction, the upstream chamber at rho0 c0 and T0.
// Not on the shared crack tables: the root finder's probes of f(Re) land in new grid cells of the
// atlas at almost every call, each a ~15 ms node build (measured: no gain over the ODE path).
ViscousConduitSolution viscousFlow(const ConduitSpec &spec, bool forward, double gamma, FlowMode mode,
                                   const GasViscosity &viscosity, double densitySound, double temperature,
                                   double ratio) {
  const ConduitGeometry geometry = forward ? spec.geometry : spec.geometry.reversed();
  const double scale = reynoldsScale(geometry, mode, densitySound, viscosity.at(temperature));
  return solveViscousConduit(geometry, gamma, ratio, mode, spec.friction, scale);
}

ConduitCharacteristic::Flux regularisedFlux(const ConduitCharacteristic &characteristic, double ratio,
                                            double band) {
  const double deficit = 1.0 - ratio;
  if (deficit >= band) {
    return characteristic.evaluateFlux(ratio);
  }
  const double matched = characteristic.evaluateFlux(1.0 - band).massFlux;
  return {matched * std::max(deficit, 0.0) / band, -matched / band};
}

// The solution at the band's edge (deficit = band) scaled down linearly to zero at equilibrium.
ConduitSolution linearBelowBand(ConduitSolution at, double deficit, double band) {
  const double scale = std::max(deficit, 0.0) / band;
  at.massFluxSlope = -at.massFlux / band;
  at.massFlux *= scale;
  at.machIn *= scale;
  at.machOut *= scale;
  at.choked = false;
  return at;
}

ConduitSolution regularised(const ConduitCharacteristic &characteristic, double ratio, double band) {
  const double deficit = 1.0 - ratio;
  if (deficit >= band) {
    return characteristic.evaluate(ratio);
  }
  return linearBelowBand(characteristic.evaluate(1.0 - band), deficit, band);
}

// The same regularisation for a real gas's characteristic at the upstream non-ideality v.
RealGasCharacteristic::Flux regularisedRealFlux(const RealGasCharacteristic &characteristic, double ratio,
                                                double v, double band) {
  const double deficit = 1.0 - ratio;
  if (deficit >= band) {
    return characteristic.evaluateFlux(ratio, v);
  }
  const RealGasCharacteristic::Flux matched = characteristic.evaluateFlux(1.0 - band, v);
  const double scale = std::max(deficit, 0.0) / band;
  return {matched.massFlux * scale, -matched.massFlux / band, matched.massFluxNonIdealitySlope * scale};
}

ConduitSolution regularisedReal(const RealGasCharacteristic &characteristic, double ratio, double v,
                                double band) {
  const double deficit = 1.0 - ratio;
  if (deficit >= band) {
    return characteristic.evaluate(ratio, v);
  }
  return linearBelowBand(characteristic.evaluate(1.0 - band, v), deficit, band);
}
// A conduit's flow from its dimensionless solution: mdot = scale Phi (scale = +-A rho0 c0, the sign
// the direction), carrying the upstream stagnation enthalpy h0.
ConduitFlow flowFrom(const ConduitSolution &solution, double scale, double enthalpy) {
  ConduitFlow flow;
  flow.massFlow = scale * solution.massFlux;
  flow.energyFlow = flow.massFlow * enthalpy;
  flow.machIn = solution.machIn;
  flow.machOut = solution.machOut;
  flow.choked = solution.choked;
  return flow;
}

} // namespace

void ChamberNetwork::buildCharacteristics(ConduitEntry &entry) const {
  // Reynolds-number friction: solved at every evaluation, the flux depends on more than Pb/P0.
  if (entry.spec.geometry.closed() || entry.spec.friction.model == FrictionModel::reynolds) {
    entry.forward.reset();
    entry.reverse.reset();
    entry.realForward.reset();
    entry.realReverse.reset();
    return;
  }
  if (realGas_) {
    entry.realForward = tables_.realGas(entry.spec.geometry, entry.spec.resolution, entry.realForward);
    entry.realReverse.reset();
    return;
  }
  entry.forward = tables_.perfectGas(entry.spec.geometry, entry.spec.resolution.gridStep);
  // Built on the first reversed flow: most conduits never reverse, and a table of a duct with
  // friction and area change costs ~17 ms.
  entry.reverse.reset();
}

const ConduitCharacteristic &ChamberNetwork::reverseCharacteristic(const ConduitEntry &entry) const {
  if (!entry.reverse) {
    entry.reverse = tables_.perfectGas(entry.spec.geometry.reversed(), entry.spec.resolution.gridStep);
  }
  return *entry.reverse;
}

ChamberNetwork::ChamberSensitivity ChamberNetwork::sensitivity(int i) const {
  ChamberSensitivity d;
  const auto &entry = chambers_[i];
  if (entry.slot < 0) {
    return d;
  }
  const ChamberState s = stateAt(i);
  // T(rho, u) by central differences: the EOS interface gives T but not its partials.
  const double hRho = 1e-6 * s.density;
  const double hU = 1e-6 * s.specificEnergy;
  const double dTdRho = (eos_->temperature(s.density + hRho, s.specificEnergy) -
                         eos_->temperature(s.density - hRho, s.specificEnergy)) /
                        (2.0 * hRho);
  const double dTdU = (eos_->temperature(s.density, s.specificEnergy + hU) -
                       eos_->temperature(s.density, s.specificEnergy - hU)) /
                      (2.0 * hU);
  // rho = m / V, u = U / m.
  const double dRho[2] = {1.0 / s.volume, 0.0};
  const double dU[2] = {-s.specificEnergy / s.mass, 1.0 / s.mass};
  const double pRho = eos_->pressureDensityDerivative(s.density, s.temperature);
  const double pT = eos_->pressureTemperatureDerivative(s.density, s.temperature);
  for (int j = 0; j < 2; ++j) {
    const double dT = dTdRho * dRho[j] + dTdU * dU[j];
    d.dPressure[j] = pRho * dRho[j] + pT * dT;
    d.dDensitySound[j] = s.soundSpeed * dRho[j] + s.density * s.soundSpeed / (2.0 * s.temperature) * dT;
    d.dEnthalpy[j] = dU[j] + d.dPressure[j] / s.density - s.pressure / (s.density * s.density) * dRho[j];
    if (realGas_ && thermo_.nonIdeality[static_cast<std::size_t>(i)] > 0.0) {
      d.dNonIdeality[j] = d.dPressure[j] / s.pressure - dRho[j] / s.density - dT / s.temperature;
    }
  }
  return d;
}

ChamberNetwork::FlowDirection ChamberNetwork::flowDirection(const ConduitEntry &entry) const {
  const auto from = static_cast<std::size_t>(entry.spec.from);
  const auto to = static_cast<std::size_t>(entry.spec.to);
  FlowDirection d;
  d.forward = thermo_.pressure[from] >= thermo_.pressure[to];
  d.up = d.forward ? from : to;
  d.down = d.forward ? to : from;
  d.area = d.forward ? entry.spec.geometry.inletArea : entry.spec.geometry.outletArea;
  d.ratio = thermo_.pressure[d.down] / thermo_.pressure[d.up];
  return d;
}

ChamberNetwork::ConduitEvaluation ChamberNetwork::evaluateConduit(int k, bool withDerivatives) const {
  ConduitEvaluation result;
  const ConduitEntry &entry = conduits_[k];
  if (entry.realForward) {
    return evaluateRealGasConduit(k, withDerivatives);
  }
  const bool viscous = entry.spec.friction.model == FrictionModel::reynolds;
  if (!entry.open || entry.spec.geometry.closed() || (!viscous && !entry.forward)) {
    return result;
  }
  const auto [forward, up, down, area, ratio] = flowDirection(entry);
  const ChamberState su = stateAt(static_cast<int>(up));
  const double sign = forward ? 1.0 : -1.0;
  const double densitySound = su.density * su.soundSpeed;
  std::optional<ViscousConduitSolution> viscousSolution;
  if (viscous) {
    viscousSolution = viscousFlow(entry.spec, forward, eos_->gamma(), mode_, viscosity_, densitySound,
                                  su.temperature, ratio);
  }
  if (!withDerivatives) {
    const ConduitSolution solution =
        viscous ? viscousSolution->flow
                : regularised(forward ? *entry.forward : reverseCharacteristic(entry), ratio,
                              entry.spec.linearFlowDeficit);
    result.flow = flowFrom(solution, sign * area * densitySound, su.enthalpy);
    return result;
  }
  const ConduitCharacteristic::Flux solution =
      viscous
          ? ConduitCharacteristic::Flux{viscousSolution->flow.massFlux, viscousSolution->flow.massFluxSlope}
          : regularisedFlux(forward ? *entry.forward : reverseCharacteristic(entry), ratio,
                            entry.spec.linearFlowDeficit);
  // Phi of a viscous conduit also depends on rho0 c0 through Re0 (viscosity at fixed T0).
  const double densitySoundGain = viscous ? 1.0 + viscousSolution->scaleLogSlope : 1.0;
  result.flow.massFlow = sign * area * densitySound * solution.massFlux;
  result.flow.energyFlow = result.flow.massFlow * su.enthalpy;
  fluxDerivatives(result, forward, sign * area, densitySound, solution.massFlux, densitySoundGain,
                  solution.massFluxSlope, 0.0, ratio, su, sensitivities_[up], sensitivities_[down]);
  return result;
}

// mdot = scale rho0 c0 Phi(Pb/P0, ln Z0) and the enthalpy it carries, differentiated with respect to
// the (m, U) of the upstream and downstream chambers, then mapped onto `from` and `to`.
// `densitySoundGain` = 1 + d ln Phi / d ln(rho0 c0) (a viscous conduit's Re0); `nonIdealitySlope` =
// dPhi / d ln Z0 (0 for a perfect gas).
void ChamberNetwork::fluxDerivatives(ConduitEvaluation &result, bool forward, double scale,
                                     double densitySound, double massFlux, double densitySoundGain,
                                     double ratioSlope, double nonIdealitySlope, double ratio,
                                     const ChamberState &up, const ChamberSensitivity &du,
                                     const ChamberSensitivity &dd) {
  double dFup[2];
  double dFdown[2];
  double dEup[2];
  double dEdown[2];
  for (int j = 0; j < 2; ++j) {
    const double dRatioUp = -ratio / up.pressure * du.dPressure[j];
    const double dRatioDown = dd.dPressure[j] / up.pressure;
    dFup[j] = scale * (du.dDensitySound[j] * massFlux * densitySoundGain +
                       densitySound * (ratioSlope * dRatioUp + nonIdealitySlope * du.dNonIdeality[j]));
    dFdown[j] = scale * densitySound * ratioSlope * dRatioDown;
    dEup[j] = dFup[j] * up.enthalpy + result.flow.massFlow * du.dEnthalpy[j];
    dEdown[j] = dFdown[j] * up.enthalpy;
  }
  for (int j = 0; j < 2; ++j) {
    result.dMassFlowFrom[j] = forward ? dFup[j] : dFdown[j];
    result.dMassFlowTo[j] = forward ? dFdown[j] : dFup[j];
    result.dEnergyFlowFrom[j] = forward ? dEup[j] : dEdown[j];
    result.dEnergyFlowTo[j] = forward ? dEdown[j] : dEup[j];
  }
}

void ChamberNetwork::conduitMassFlow(int k, double &massFlow, double &energyFlow) const {
  const ConduitEntry &entry = conduits_[static_cast<std::size_t>(k)];
  massFlow = 0.0;
  energyFlow = 0.0;
  if (entry.realForward) {
    realGasMassFlow(k, massFlow, energyFlow);
    return;
  }
  const bool viscous = entry.spec.friction.model == FrictionModel::reynolds;
  if (!entry.open || entry.spec.geometry.closed() || (!viscous && !entry.forward)) {
    return;
  }
  const ChamberArrays &a = thermo_;
  const auto [forward, up, down, area, ratio] = flowDirection(entry);
  const double flux = viscous ? viscousFlow(entry.spec, forward, eos_->gamma(), mode_, viscosity_,
                                            a.density[up] * a.soundSpeed[up], a.temperature[up], ratio)
                                    .flow.massFlux
                              : regularisedFlux(forward ? *entry.forward : reverseCharacteristic(entry),
                                                ratio, entry.spec.linearFlowDeficit)
                                    .massFlux;
  massFlow = (forward ? area : -area) * a.density[up] * a.soundSpeed[up] * flux;
  energyFlow = massFlow * a.enthalpy[up];
}

const RealGasCharacteristic &ChamberNetwork::realGasReverse(const ConduitEntry &entry) const {
  if (!entry.realReverse) {
    entry.realReverse = tables_.realGas(entry.spec.geometry.reversed(), entry.spec.resolution);
  }
  return *entry.realReverse;
}

// mdot = A rho0 sqrt(gamma R T0) Phi(Pb/P0, v0): with v = ln Z0 of the upstream chamber, Phi
// carries the real-gas isentrope and duct flow; d(mdot) gains the term dPhi/dv dv.
ChamberNetwork::ConduitEvaluation ChamberNetwork::evaluateRealGasConduit(int k, bool withDerivatives) const {
  ConduitEvaluation result;
  const ConduitEntry &entry = conduits_[static_cast<std::size_t>(k)];
  if (!entry.open) {
    return result;
  }
  const auto [forward, up, down, area, ratio] = flowDirection(entry);
  const ChamberState su = stateAt(static_cast<int>(up));
  const double v = thermo_.nonIdeality[up];
  const RealGasCharacteristic &characteristic = forward ? *entry.realForward : realGasReverse(entry);
  const double sign = forward ? 1.0 : -1.0;
  const double densitySound = su.density * su.soundSpeed;
  if (!withDerivatives) {
    const ConduitSolution solution = regularisedReal(characteristic, ratio, v, entry.spec.linearFlowDeficit);
    result.flow = flowFrom(solution, sign * area * densitySound, su.enthalpy);
    return result;
  }
  const RealGasCharacteristic::Flux solution =
      regularisedRealFlux(characteristic, ratio, v, entry.spec.linearFlowDeficit);
  result.flow.massFlow = sign * area * densitySound * solution.massFlux;
  result.flow.energyFlow = result.flow.massFlow * su.enthalpy;
  fluxDerivatives(result, forward, sign * area, densitySound, solution.massFlux, 1.0, solution.massFluxSlope,
                  solution.massFluxNonIdealitySlope, ratio, su, sensitivities_[up], sensitivities_[down]);
  return result;
}

void ChamberNetwork::realGasMassFlow(int k, double &massFlow, double &energyFlow) const {
  const ConduitEntry &entry = conduits_[static_cast<std::size_t>(k)];
  massFlow = 0.0;
  energyFlow = 0.0;
  if (!entry.open) {
    return;
  }
  const ChamberArrays &a = thermo_;
  const auto [forward, up, down, area, ratio] = flowDirection(entry);
  const RealGasCharacteristic &characteristic = forward ? *entry.realForward : realGasReverse(entry);
  const double deficit = 1.0 - ratio;
  // regularisedRealFlux() without the slopes.
  const double band = entry.spec.linearFlowDeficit;
  const double flux = deficit >= band ? characteristic.massFlux(ratio, a.nonIdeality[up])
                                      : characteristic.massFlux(1.0 - band, a.nonIdeality[up]) *
                                            std::max(deficit, 0.0) / band;
  massFlow = (forward ? area : -area) * a.density[up] * a.soundSpeed[up] * flux;
  energyFlow = massFlow * a.enthalpy[up];
}

} // namespace blast::gas
