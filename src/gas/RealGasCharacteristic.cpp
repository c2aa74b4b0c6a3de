#include "blast/gas/RealGasCharacteristic.h"

#include "blast/core/Error.h"
#include "blast/gas/RealGasConduit.h"

#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <utility>

namespace blast::gas {
namespace {

// Any temperature gives the same dimensionless characteristic (the EOS contract above).
constexpr double referenceTemperature = 1000.0;

// Fritsch-Carlson limiting of the node slopes: the cubic Hermite interpolant is then monotone
// on every interval where the data are (Fritsch & Carlson, SIAM J. Numer. Anal. 17, 1980).
void limitSlopes(double delta, double &slopeLeft, double &slopeRight) {
  if (delta == 0.0) {
    slopeLeft = 0.0;
    slopeRight = 0.0;
    return;
  }
  double alpha = std::max(slopeLeft / delta, 0.0);
  double beta = std::max(slopeRight / delta, 0.0);
  const double norm = alpha * alpha + beta * beta;
  if (norm > 9.0) {
    const double tau = 3.0 / std::sqrt(norm);
    alpha *= tau;
    beta *= tau;
  }
  slopeLeft = alpha * delta;
  slopeRight = beta * delta;
}

} // namespace

// One column: Phi(Pb/P0) and dPhi/dv at a fixed non-ideality.
class RealGasCharacteristic::Column {
public:
  struct Value {
    double massFlux = 0.0;
    double massFluxSlope = 0.0;   // dPhi/dr
    double nonIdeality = 0.0;     // D = dPhi/dv
    double nonIdealitySlope = 0.0; // dD/dr
  };

  Column(const ConduitChoking &choking, const std::function<ConduitSolution(double)> &solve, int intervals)
      : choking_(choking), chokeRoot_(std::sqrt(std::max(1.0 - choking.backPressureRatio, 0.0))),
        spacing_(1.0 / static_cast<double>(intervals)) {
    const auto count = static_cast<std::size_t>(intervals);
    nodes_.assign(count + 1, Node{});
    machIn_.assign(count + 1, 0.0);
    machOut_.assign(count + 1, 0.0);
    for (std::size_t i = 0; i <= count; ++i) {
      const double u = static_cast<double>(i) * spacing_;
      Node &node = nodes_[i];
      if (i == count) {
        node.flux = choking.massFlux; // ds/du vanishes at choking, so does dPhi/du
        machIn_[i] = choking.inletMach;
        machOut_[i] = choking.exitMach;
        const double s = rootAt(1.0 - 1e-4 * spacing_);
        chokeRootSlope_ = solve(1.0 - s * s).massFluxRootSlope;
      } else if (i == 0) {
        // No flow at s = 0; the limit slope from a point close to it (Phi/s is within O(s^2) of it).
        const double s = 1e-4 * chokeRoot_;
        node.fluxSlope = solve(1.0 - s * s).massFluxRootSlope * rootRate(0.0);
      } else {
        const double s = rootAt(u);
        const ConduitSolution solution = solve(1.0 - s * s);
        node.flux = solution.massFlux;
        node.fluxSlope = solution.massFluxRootSlope * rootRate(u);
        machIn_[i] = solution.machIn;
        machOut_[i] = solution.machOut;
      }
    }
    for (std::size_t i = 0; i < count; ++i) {
      const double delta = (nodes_[i + 1].flux - nodes_[i].flux) / spacing_;
      double left = nodes_[i].fluxSlope;
      double right = nodes_[i + 1].fluxSlope;
      limitSlopes(delta, left, right);
      nodes_[i].fluxSlope = std::min(nodes_[i].fluxSlope, left);
      nodes_[i + 1].fluxSlope = std::min(nodes_[i + 1].fluxSlope, right);
    }
  }

  [[nodiscard]] const ConduitChoking &choking() const { return choking_; }
  [[nodiscard]] bool hasNonIdealitySlopes() const { return slopesBuilt_; }

  // D = dPhi/dv at this column's nodes from the columns at v - dv and v + dv (lower and upper;
  // weights (-1, 1)/(2 dv)), or one-sided at v = 0 from v + dv and v + 2 dv.
  void setNonIdealitySlopes(const Column *lower, const Column &upper, const Column &further, double dv) {
    const std::size_t count = nodes_.size() - 1;
    const auto slopeOf = [&](double r) {
      const Value b = upper.at(r);
      if (lower != nullptr) {
        const Value a = lower->at(r);
        return std::make_pair((b.massFlux - a.massFlux) / (2.0 * dv), (b.massFluxSlope - a.massFluxSlope) / (2.0 * dv));
      }
      const Value a = at(r);
      const Value c = further.at(r);
      return std::make_pair((-3.0 * a.massFlux + 4.0 * b.massFlux - c.massFlux) / (2.0 * dv),
                            (-3.0 * a.massFluxSlope + 4.0 * b.massFluxSlope - c.massFluxSlope) / (2.0 * dv));
    };
    for (std::size_t i = 0; i <= count; ++i) {
      const double u = static_cast<double>(i) * spacing_;
      Node &node = nodes_[i];
      if (i == 0) {
        // Phi ~ K(v) s at s -> 0: D ~ K'(v) s, so dD/du = K'(v) ds/du.
        const auto limit = [](const Column &c) { return c.nodes_[0].fluxSlope / c.rootRate(0.0); };
        const double k = lower != nullptr ? (limit(upper) - limit(*lower)) / (2.0 * dv)
                                          : (-3.0 * limit(*this) + 4.0 * limit(upper) - limit(further)) / (2.0 * dv);
        node.slope = 0.0;
        node.slopeRate = k * rootRate(0.0);
        continue;
      }
      if (i == count) {
        // On the choked plateau D is the slope of the choked flux; the choking node takes it too,
        // so that D stays continuous in r (next to choking a neighbour's flux may still rise
        // like sqrt(r_c - r), which a difference at r_c would pick up instead).
        const double own = choking_.massFlux;
        node.slope = lower != nullptr
                         ? (upper.choking_.massFlux - lower->choking_.massFlux) / (2.0 * dv)
                         : (-3.0 * own + 4.0 * upper.choking_.massFlux - further.choking_.massFlux) / (2.0 * dv);
        node.slopeRate = 0.0;
        continue;
      }
      const double s = rootAt(u);
      const auto [d, dr] = slopeOf(1.0 - s * s);
      node.slope = d;
      node.slopeRate = dr * (-2.0 * s) * rootRate(u); // dD/du = dD/dr dr/ds ds/du
    }
    slopesBuilt_ = true;
  }

  // r in [0, 1).
  [[nodiscard]] Value at(double r) const {
    if (r <= choking_.backPressureRatio) {
      return {choking_.massFlux, 0.0, nodes_.back().slope, 0.0};
    }
    const double s = std::sqrt(1.0 - r);
    const double remaining = std::sqrt(std::max(1.0 - s / chokeRoot_, 0.0)); // 1 - u
    const double position = (1.0 - remaining) / spacing_;
    const std::size_t i = std::min(static_cast<std::size_t>(position), nodes_.size() - 2);
    const double t = position - static_cast<double>(i);
    const Node &a = nodes_[i];
    const Node &b = nodes_[i + 1];
    // Cubic Hermite basis on [0, 1] and its derivative.
    const double t2 = t * t;
    const double t3 = t2 * t;
    const double h = spacing_;
    const double h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
    const double h10 = (t3 - 2.0 * t2 + t) * h;
    const double h01 = -2.0 * t3 + 3.0 * t2;
    const double h11 = (t3 - t2) * h;
    const double d00 = (6.0 * t2 - 6.0 * t) / h;
    const double d10 = 3.0 * t2 - 4.0 * t + 1.0;
    const double d11 = 3.0 * t2 - 2.0 * t;
    Value out;
    out.massFlux = h00 * a.flux + h10 * a.fluxSlope + h01 * b.flux + h11 * b.fluxSlope;
    out.nonIdeality = h00 * a.slope + h10 * a.slopeRate + h01 * b.slope + h11 * b.slopeRate;
    const double fluxRate = d00 * (a.flux - b.flux) + d10 * a.fluxSlope + d11 * b.fluxSlope;
    const double slopeRate = d00 * (a.slope - b.slope) + d10 * a.slopeRate + d11 * b.slopeRate;
    // Next to choking d/du and ds/du both vanish: use the exact limit there.
    const double rate = 2.0 * chokeRoot_ * remaining; // ds/du
    const bool nearChoke = remaining <= 1e-6;
    const double rootSlope = nearChoke ? chokeRootSlope_ : std::max(fluxRate / rate, 0.0);
    out.massFluxSlope = -rootSlope / (2.0 * s);
    out.nonIdealitySlope = nearChoke ? 0.0 : -slopeRate / rate / (2.0 * s);
    return out;
  }

  // Mach numbers linear between nodes (observers only).
  void machNumbers(double r, double &machIn, double &machOut) const {
    const double s = std::sqrt(1.0 - r);
    const double position = (1.0 - std::sqrt(std::max(1.0 - s / chokeRoot_, 0.0))) / spacing_;
    const std::size_t i = std::min(static_cast<std::size_t>(position), machIn_.size() - 2);
    const double t = position - static_cast<double>(i);
    machIn = (1.0 - t) * machIn_[i] + t * machIn_[i + 1];
    machOut = (1.0 - t) * machOut_[i] + t * machOut_[i + 1];
  }

private:
  struct Node {
    double flux = 0.0;      // Phi
    double fluxSlope = 0.0; // dPhi/du
    double slope = 0.0;     // D = dPhi/dv
    double slopeRate = 0.0; // dD/du
  };
  [[nodiscard]] double rootAt(double u) const { return chokeRoot_ * u * (2.0 - u); }
  [[nodiscard]] double rootRate(double u) const { return 2.0 * chokeRoot_ * (1.0 - u); } // ds/du

  ConduitChoking choking_;
  double chokeRoot_ = 0.0;      // s_c
  double chokeRootSlope_ = 0.0; // dPhi/ds just above the choking back pressure
  double spacing_ = 1.0;        // in u
  bool slopesBuilt_ = false;
  std::vector<Node> nodes_;
  std::vector<double> machIn_;
  std::vector<double> machOut_;
};

RealGasCharacteristic::RealGasCharacteristic(const ConduitGeometry &geometry,
                                             std::shared_ptr<const EquationOfState> eos, FlowMode mode,
                                             double spacing, int intervals)
    : geometry_(geometry), eos_(std::move(eos)), mode_(mode), intervals_(intervals), spacing_(spacing) {
  if (!eos_) {
    throw Error("real-gas conduit characteristic: no equation of state");
  }
  if (!(spacing > 0.0 && spacing <= 1.0) || intervals < 8) {
    throw Error("real-gas conduit characteristic: the spacing must be in (0, 1] and >= 8 intervals are needed");
  }
}

RealGasCharacteristic::~RealGasCharacteristic() = default;

int RealGasCharacteristic::builtColumns() const {
  return static_cast<int>(
      std::count_if(columns_.begin(), columns_.end(), [](const auto &c) { return c != nullptr; }));
}

double RealGasCharacteristic::nonIdeality(double density, double temperature, double pressure,
                                          double gasConstant) {
  return std::max(std::log(pressure / (density * gasConstant * temperature)), 0.0);
}

double RealGasCharacteristic::densityAt(double nonIdeality) const {
  const double r = eos_->gasConstant();
  const auto residual = [&](double rho) {
    return RealGasCharacteristic::nonIdeality(rho, referenceTemperature,
                                              eos_->pressure(rho, referenceTemperature), r) -
           nonIdeality;
  };
  const double upperLimit = std::isfinite(eos_->maxDensity()) ? eos_->maxDensity() * (1.0 - 1e-12) : 1e12;
  double upper = std::min(1.0, 0.5 * upperLimit);
  while (residual(upper) < 0.0) {
    if (upper >= upperLimit) {
      throw SolverError("the '" + eos_->name() + "' EOS does not reach the non-ideality ln Z = " +
                        std::to_string(nonIdeality) + " below its largest density");
    }
    upper = std::min(4.0 * upper, upperLimit);
  }
  double lower = 0.25 * upper;
  while (residual(lower) > 0.0) {
    lower *= 0.25;
  }
  boost::math::tools::eps_tolerance<double> tolerance(50);
  std::uintmax_t iterations = 200;
  const auto [a, b] = boost::math::tools::toms748_solve(residual, lower, upper, tolerance, iterations);
  return 0.5 * (a + b);
}

RealGasCharacteristic::Column &RealGasCharacteristic::values(std::size_t j) const {
  if (j >= columns_.size()) {
    columns_.resize(j + 1);
  }
  auto &slot = columns_[j];
  if (!slot) {
    if (j == 0) {
      // The perfect-gas limit: the closed forms of the EOS's gamma.
      const double gamma = eos_->gamma();
      slot = std::make_unique<Column>(
          conduitChoking(geometry_, gamma, mode_),
          [&](double r) { return solveConduit(geometry_, gamma, r, mode_); }, intervals_);
    } else {
      const RealGasConduit conduit(geometry_, *eos_, densityAt(static_cast<double>(j) * spacing_),
                                   referenceTemperature, mode_);
      slot = std::make_unique<Column>(conduit.choking(), [&](double r) { return conduit.solve(r); },
                                      intervals_);
    }
  }
  return *slot;
}

const RealGasCharacteristic::Column &RealGasCharacteristic::column(std::size_t j) const {
  Column &c = values(j);
  if (!c.hasNonIdealitySlopes()) {
    if (j == 0) {
      c.setNonIdealitySlopes(nullptr, values(1), values(2), spacing_);
    } else {
      const Column &lower = values(j - 1);
      const Column &upper = values(j + 1);
      c.setNonIdealitySlopes(&lower, upper, upper, spacing_);
    }
  }
  return c;
}

RealGasCharacteristic::Flux RealGasCharacteristic::evaluateFlux(double backPressureRatio,
                                                                double nonIdeality) const {
  if (geometry_.closed() || !(backPressureRatio < 1.0)) {
    if (std::isnan(backPressureRatio)) {
      throw SolverError("conduit: back pressure ratio Pb/P0 is NaN");
    }
    return {};
  }
  const double r = std::max(backPressureRatio, 0.0);
  const double position = std::max(nonIdeality, 0.0) / spacing_;
  const auto j = static_cast<std::size_t>(position);
  const double t = position - static_cast<double>(j);
  const Column::Value a = column(j).at(r);
  const Column::Value b = column(j + 1).at(r);
  // Cubic Hermite in v between the two columns.
  const double t2 = t * t;
  const double t3 = t2 * t;
  const double h = spacing_;
  const double h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
  const double h10 = (t3 - 2.0 * t2 + t) * h;
  const double h01 = -2.0 * t3 + 3.0 * t2;
  const double h11 = (t3 - t2) * h;
  Flux out;
  out.massFlux = h00 * a.massFlux + h10 * a.nonIdeality + h01 * b.massFlux + h11 * b.nonIdeality;
  out.massFluxSlope =
      h00 * a.massFluxSlope + h10 * a.nonIdealitySlope + h01 * b.massFluxSlope + h11 * b.nonIdealitySlope;
  out.massFluxNonIdealitySlope = ((6.0 * t2 - 6.0 * t) * (a.massFlux - b.massFlux)) / h +
                                 (3.0 * t2 - 4.0 * t + 1.0) * a.nonIdeality +
                                 (3.0 * t2 - 2.0 * t) * b.nonIdeality;
  return out;
}

ConduitSolution RealGasCharacteristic::evaluate(double backPressureRatio, double nonIdeality) const {
  ConduitSolution out;
  if (geometry_.closed() || !(backPressureRatio < 1.0)) {
    if (std::isnan(backPressureRatio)) {
      throw SolverError("conduit: back pressure ratio Pb/P0 is NaN");
    }
    return out;
  }
  const Flux flux = evaluateFlux(backPressureRatio, nonIdeality);
  const double r = std::max(backPressureRatio, 0.0);
  const double position = std::max(nonIdeality, 0.0) / spacing_;
  const auto j = static_cast<std::size_t>(position);
  const double t = position - static_cast<double>(j);
  const Column &a = column(j);
  const Column &b = column(j + 1);
  out.massFlux = flux.massFlux;
  out.massFluxSlope = flux.massFluxSlope;
  out.massFluxRootSlope = -2.0 * std::sqrt(1.0 - r) * flux.massFluxSlope;
  const double chokeRatio = (1.0 - t) * a.choking().backPressureRatio + t * b.choking().backPressureRatio;
  out.choked = r <= chokeRatio;
  double inA = a.choking().inletMach;
  double outA = a.choking().exitMach;
  double inB = b.choking().inletMach;
  double outB = b.choking().exitMach;
  if (r > a.choking().backPressureRatio) {
    a.machNumbers(r, inA, outA);
  }
  if (r > b.choking().backPressureRatio) {
    b.machNumbers(r, inB, outB);
  }
  out.machIn = (1.0 - t) * inA + t * inB;
  out.machOut = (1.0 - t) * outA + t * outB;
  out.exitPressureRatio = out.choked ? chokeRatio : r;
  return out;
}

} // namespace blast::gas
