#include "blast/gas/ConduitCharacteristic.h"

#include "ConduitDuct.h"
#include "MonotoneHermite.h"
#include "blast/core/Error.h"

#include <algorithm>
#include <cmath>

namespace blast::gas {
namespace {

// PCHIP node slopes (weighted harmonic mean of the neighbouring secants) for data without exact slopes.
double harmonicSlope(double deltaLeft, double deltaRight) {
  if (deltaLeft * deltaRight <= 0.0) {
    return 0.0;
  }
  return 2.0 / (1.0 / deltaLeft + 1.0 / deltaRight);
}

} // namespace

ConduitCharacteristic::ConduitCharacteristic(const ConduitGeometry &geometry, double gamma, FlowMode mode,
                                             int intervals)
    : geometry_(geometry), gamma_(gamma), mode_(mode) {
  if (intervals < 8) {
    throw Error("conduit characteristic: at least 8 table intervals are needed");
  }
  const detail::Duct duct = detail::makeDuct(geometry, gamma, mode);
  closed_ = duct.closed;
  choking_ = detail::chokingOf(duct); // no flow at all when closed
  if (closed_) {
    return;
  }
  chokeRoot_ = std::sqrt(std::max(1.0 - choking_.backPressureRatio, 0.0));
  const auto count = static_cast<std::size_t>(intervals);
  spacing_ = 1.0 / static_cast<double>(count);
  nodes_.resize(count + 1);
  const auto rootAt = [&](double u) { return chokeRoot_ * u * (2.0 - u); };
  // ds/du = 2 s_c (1 - u).
  const auto rootRate = [&](double u) { return 2.0 * chokeRoot_ * (1.0 - u); };
  for (std::size_t i = 0; i <= count; ++i) {
    Node &node = nodes_[i];
    const double u = static_cast<double>(i) * spacing_;
    if (i == count) {
      // ds/du vanishes at choking, so does dPhi/du.
      node = {choking_.massFlux, 0.0, choking_.inletMach, 0.0, choking_.exitMach, 0.0};
      const double s = rootAt(1.0 - 1e-4 * spacing_);
      chokeRootSlope_ = detail::solveWithChoking(duct, choking_, 1.0 - s * s).massFluxRootSlope;
      continue;
    }
    if (i == 0) {
      // No flow at s = 0; the limit slopes from a point close to it: Phi/s deviates from its
      // limit by O(s^2) ~ 1e-8, while 1 - s^2 still holds s^2 to 1e-8.
      const double s = 1e-4 * chokeRoot_;
      const ConduitSolution near = detail::solveWithChoking(duct, choking_, 1.0 - s * s);
      const double rate = rootRate(0.0);
      node = {0.0, near.massFluxRootSlope * rate, 0.0, near.machIn / s * rate, 0.0, near.machOut / s * rate};
      continue;
    }
    const double s = rootAt(u);
    const ConduitSolution solution = detail::solveWithChoking(duct, choking_, 1.0 - s * s);
    node = {solution.massFlux, solution.massFluxRootSlope * rootRate(u),
            solution.machIn,   0.0,
            solution.machOut,  0.0};
  }
  // Mach slopes by PCHIP from the data; flux slopes exact, then limited for monotonicity.
  for (std::size_t i = 1; i <= count; ++i) {
    const double deltaLeft = (nodes_[i].machIn - nodes_[i - 1].machIn) / spacing_;
    const double deltaLeftOut = (nodes_[i].machOut - nodes_[i - 1].machOut) / spacing_;
    if (i < count) {
      const double deltaRight = (nodes_[i + 1].machIn - nodes_[i].machIn) / spacing_;
      const double deltaRightOut = (nodes_[i + 1].machOut - nodes_[i].machOut) / spacing_;
      nodes_[i].machInSlope = harmonicSlope(deltaLeft, deltaRight);
      nodes_[i].machOutSlope = harmonicSlope(deltaLeftOut, deltaRightOut);
    } else {
      nodes_[i].machInSlope = std::max(deltaLeft, 0.0);
      nodes_[i].machOutSlope = std::max(deltaLeftOut, 0.0);
    }
  }
  detail::limitMonotone(nodes_, spacing_, &Node::massFlux, &Node::massFluxSlope);
  // What a blend of this table takes, once instead of at every blend (most of a blend's time).
  logFlux_.resize(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    logFlux_[i] = std::log(i == 0 ? nodes_[0].massFluxSlope : nodes_[i].massFlux);
  }
}

std::unique_ptr<ConduitCharacteristic>
ConduitCharacteristic::blended(const ConduitGeometry &geometry,
                               const std::array<const ConduitCharacteristic *, 4> &tables,
                               const std::array<double, 4> &weights) {
  const ConduitCharacteristic &first = *tables[0];
  std::unique_ptr<ConduitCharacteristic> out(
      new ConduitCharacteristic(Unfilled{}, geometry, first.gamma_, first.mode_));
  for (const ConduitCharacteristic *table : tables) {
    if (table->closed_ || table->nodes_.size() != first.nodes_.size() || table->gamma_ != first.gamma_) {
      throw Error("conduit characteristic: blended tables must be open and of one size and gamma");
    }
  }
  out->spacing_ = first.spacing_;
  out->nodes_.assign(first.nodes_.size(), Node{0.0, 0.0, 0.0, 0.0, 0.0, 0.0});
  // Phi = prod Phi_k^w_k at equal u: d Phi/du = Phi sum w_k (dPhi_k/du)/Phi_k, and at u = 0 (Phi = 0,
  // Phi_k ~ Phi_k'(0) u) Phi'(0) = prod Phi_k'(0)^w_k.
  double logRoot = 0.0;
  double logChokeFlux = 0.0;
  ConduitChoking &choking = out->choking_;
  choking = ConduitChoking{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  bool supersonic = true;
  for (std::size_t k = 0; k < 4; ++k) {
    const ConduitCharacteristic &t = *tables[k];
    const double w = weights[k];
    logRoot += w * std::log(t.chokeRoot_);
    logChokeFlux += w * std::log(t.choking_.massFlux);
    choking.inletMach += w * t.choking_.inletMach;
    choking.exitMach += w * t.choking_.exitMach;
    supersonic = supersonic && t.choking_.supersonicExitPressureRatio > 0.0;
    choking.supersonicExitPressureRatio += w * t.choking_.supersonicExitPressureRatio;
    choking.supersonicExitMach += w * t.choking_.supersonicExitMach;
  }
  out->chokeRoot_ = std::exp(logRoot);
  choking.massFlux = std::exp(logChokeFlux);
  choking.backPressureRatio = 1.0 - out->chokeRoot_ * out->chokeRoot_;
  if (!supersonic) {
    choking.supersonicExitPressureRatio = -1.0;
    choking.supersonicExitMach = 0.0;
  }
  const std::size_t count = first.nodes_.size();
  std::vector<double> logFlux(count, 0.0);
  std::vector<double> logRate(count, 0.0);
  for (std::size_t k = 0; k < 4; ++k) {
    const ConduitCharacteristic &t = *tables[k];
    const double w = weights[k];
    out->chokeRootSlope_ += w * t.chokeRootSlope_ / t.choking_.massFlux * t.chokeRoot_;
    for (std::size_t i = 0; i < count; ++i) {
      const Node &a = t.nodes_[i];
      Node &b = out->nodes_[i];
      const double logOwn =
          t.logFlux_.empty() ? std::log(i == 0 ? a.massFluxSlope : a.massFlux) : t.logFlux_[i];
      logFlux[i] += w * logOwn;
      if (i > 0) {
        logRate[i] += w * a.massFluxSlope / a.massFlux;
      }
      b.machIn += w * a.machIn;
      b.machInSlope += w * a.machInSlope;
      b.machOut += w * a.machOut;
      b.machOutSlope += w * a.machOutSlope;
    }
  }
  // dPhi/ds of the blend next to choking, with ds_k/ds = s_c,k / s_c.
  out->chokeRootSlope_ *= choking.massFlux / out->chokeRoot_;
  for (std::size_t i = 0; i < count; ++i) {
    Node &b = out->nodes_[i];
    if (i == 0) {
      b.massFlux = 0.0;
      b.massFluxSlope = std::exp(logFlux[0]);
    } else {
      b.massFlux = std::exp(logFlux[i]);
      b.massFluxSlope = b.massFlux * logRate[i];
    }
  }
  return out;
}

ConduitSolution ConduitCharacteristic::chokedState(double backPressureRatio) const {
  detail::Duct duct;
  duct.gamma = gamma_;
  duct.areaRatio = mode_ == FlowMode::paper ? 1.0 : geometry_.outletArea / geometry_.inletArea;
  return detail::chokedSolution(duct, choking_, backPressureRatio);
}

ConduitSolution ConduitCharacteristic::evaluate(double backPressureRatio) const {
  if (closed_ || !(backPressureRatio < 1.0)) {
    if (std::isnan(backPressureRatio)) {
      throw SolverError("conduit: back pressure ratio Pb/P0 is NaN");
    }
    return ConduitSolution{};
  }
  const double r = std::max(backPressureRatio, 0.0);
  if (r <= choking_.backPressureRatio) {
    return chokedState(r);
  }
  const double s = std::sqrt(1.0 - r);
  const double remaining = std::sqrt(std::max(1.0 - s / chokeRoot_, 0.0)); // 1 - u
  const double position = (1.0 - remaining) / spacing_;
  const std::size_t last = nodes_.size() - 2;
  const std::size_t i = std::min(static_cast<std::size_t>(position), last);
  const double t = position - static_cast<double>(i);
  const Node &a = nodes_[i];
  const Node &b = nodes_[i + 1];
  // Cubic Hermite basis on [0, 1] and its derivative.
  const double t2 = t * t;
  const double t3 = t2 * t;
  const double h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
  const double h10 = t3 - 2.0 * t2 + t;
  const double h01 = -2.0 * t3 + 3.0 * t2;
  const double h11 = t3 - t2;
  const double d00 = 6.0 * t2 - 6.0 * t;
  const double d10 = 3.0 * t2 - 4.0 * t + 1.0;
  const double d11 = 3.0 * t2 - 2.0 * t;
  const double h = spacing_;
  ConduitSolution out;
  out.massFlux = h00 * a.massFlux + h10 * h * a.massFluxSlope + h01 * b.massFlux + h11 * h * b.massFluxSlope;
  const double rate = 2.0 * chokeRoot_ * remaining; // ds/du
  const double fluxRate =
      (d00 * (a.massFlux - b.massFlux)) / h + d10 * a.massFluxSlope + d11 * b.massFluxSlope;
  // Next to choking dPhi/du and ds/du both vanish: use the exact limit there.
  out.massFluxRootSlope = remaining > 1e-6 ? std::max(fluxRate / rate, 0.0) : chokeRootSlope_;
  out.massFluxSlope = -out.massFluxRootSlope / (2.0 * s);
  out.machIn = h00 * a.machIn + h10 * h * a.machInSlope + h01 * b.machIn + h11 * h * b.machInSlope;
  out.machOut = h00 * a.machOut + h10 * h * a.machOutSlope + h01 * b.machOut + h11 * h * b.machOutSlope;
  out.choked = false;
  out.exitPressureRatio = r;
  return out;
}

ConduitCharacteristic::Flux ConduitCharacteristic::evaluateFlux(double backPressureRatio) const {
  if (closed_ || !(backPressureRatio < 1.0)) {
    if (std::isnan(backPressureRatio)) {
      throw SolverError("conduit: back pressure ratio Pb/P0 is NaN");
    }
    return {};
  }
  const double r = std::max(backPressureRatio, 0.0);
  if (r <= choking_.backPressureRatio) {
    return {choking_.massFlux, 0.0};
  }
  // The same interpolation as evaluate(), for Phi alone.
  const double s = std::sqrt(1.0 - r);
  const double remaining = std::sqrt(std::max(1.0 - s / chokeRoot_, 0.0));
  const double position = (1.0 - remaining) / spacing_;
  const std::size_t i = std::min(static_cast<std::size_t>(position), nodes_.size() - 2);
  const double t = position - static_cast<double>(i);
  const Node &a = nodes_[i];
  const Node &b = nodes_[i + 1];
  const double t2 = t * t;
  const double t3 = t2 * t;
  const double h = spacing_;
  Flux out;
  out.massFlux = (2.0 * t3 - 3.0 * t2 + 1.0) * a.massFlux + (t3 - 2.0 * t2 + t) * h * a.massFluxSlope +
                 (-2.0 * t3 + 3.0 * t2) * b.massFlux + (t3 - t2) * h * b.massFluxSlope;
  const double rate = 2.0 * chokeRoot_ * remaining;
  const double fluxRate = ((6.0 * t2 - 6.0 * t) * (a.massFlux - b.massFlux)) / h +
                          (3.0 * t2 - 4.0 * t + 1.0) * a.massFluxSlope +
                          (3.0 * t2 - 2.0 * t) * b.massFluxSlope;
  const double rootSlope = remaining > 1e-6 ? std::max(fluxRate / rate, 0.0) : chokeRootSlope_;
  out.massFluxSlope = -rootSlope / (2.0 * s);
  return out;
}

} // namespace blast::gas
