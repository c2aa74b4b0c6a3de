#include "blast/gas/RealGasCharacteristic.h"

#include "MonotoneHermite.h"
#include "blast/core/Error.h"
#include "blast/core/NumberText.h"
#include "blast/gas/RealGasConduit.h"

#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <utility>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace blast::gas {
namespace {

// Any temperature gives the same dimensionless characteristic (the EOS contract above).
constexpr double referenceTemperature = 1000.0;

// work(k) for k in [0, n) as tasks on OpenMP's threads: inside a parallel region (a code that
// embeds the gas in its own) as tasks of its team, else in a region of their own. Each k writes only its own
// results; the failure of the smallest k is rethrown, as a loop in order would have thrown it.
template <class Work> void runTasks(std::size_t n, const Work &work) {
  std::vector<std::exception_ptr> failures(n);
  const auto guarded = [&](std::size_t k) {
    try {
      work(k);
    } catch (...) {
      failures[k] = std::current_exception();
    }
  };
#if defined(_OPENMP)
  const auto count = static_cast<long>(n);
  if (omp_in_parallel() != 0) {
#pragma omp taskloop grainsize(1)
    for (long k = 0; k < count; ++k) {
      guarded(static_cast<std::size_t>(k));
    }
  } else {
#pragma omp parallel
#pragma omp single
#pragma omp taskloop grainsize(1)
    for (long k = 0; k < count; ++k) {
      guarded(static_cast<std::size_t>(k));
    }
  }
#else
  for (std::size_t k = 0; k < n; ++k) {
    guarded(k);
  }
#endif
  for (const auto &failure : failures) {
    if (failure) {
      std::rethrow_exception(failure);
    }
  }
}

// Cubic Hermite basis on [0, 1], h10 and h11 already times the spacing h.
struct HermiteValue {
  double h00, h10, h01, h11;
  HermiteValue(double t, double h) {
    const double t2 = t * t;
    const double t3 = t2 * t;
    h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
    h10 = (t3 - 2.0 * t2 + t) * h;
    h01 = -2.0 * t3 + 3.0 * t2;
    h11 = (t3 - t2) * h;
  }
  [[nodiscard]] double value(double a, double da, double b, double db) const {
    return h00 * a + h10 * da + h01 * b + h11 * db;
  }
};

// The same with its derivative.
struct Hermite {
  double h00, h10, h01, h11, d00, d10, d11; // d00 = d/dt h00 / h (d01 = -d00)
  Hermite(double t, double h) {
    const double t2 = t * t;
    const double t3 = t2 * t;
    h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
    h10 = (t3 - 2.0 * t2 + t) * h;
    h01 = -2.0 * t3 + 3.0 * t2;
    h11 = (t3 - t2) * h;
    d00 = (6.0 * t2 - 6.0 * t) / h;
    d10 = 3.0 * t2 - 4.0 * t + 1.0;
    d11 = 3.0 * t2 - 2.0 * t;
  }
  [[nodiscard]] double value(double a, double da, double b, double db) const {
    return h00 * a + h10 * da + h01 * b + h11 * db;
  }
  [[nodiscard]] double slope(double a, double da, double b, double db) const {
    return d00 * (a - b) + d10 * da + d11 * db;
  }
};

} // namespace

// One column: Phi on the nodes u_i = i/N at a fixed non-ideality v, with dPhi/dv there.
class RealGasCharacteristic::Column {
public:
  struct Node {
    double flux = 0.0;      // Phi
    double fluxSlope = 0.0; // dPhi/du
    double slope = 0.0;     // D = dPhi/dv at fixed u
    double slopeRate = 0.0; // dD/du
  };

  Column(const ConduitChoking &choking, const std::function<ConduitSolution(double)> &solve, int intervals)
      : choking_(choking), chokeRoot_(std::sqrt(std::max(1.0 - choking.backPressureRatio, 0.0))),
        spacing_(1.0 / static_cast<double>(intervals)) {
    const auto count = static_cast<std::size_t>(intervals);
    nodes_.assign(count + 1, Node{});
    machIn_.assign(count + 1, 0.0);
    machOut_.assign(count + 1, 0.0);
    // Each node is a solution of its own (a root of the duct ODE's exit pressure, ~15 integrations
    // of it), written to its own slot: they are solved as tasks on OpenMP's threads (a coupled run
    // builds columns while the solid's threads wait), and the column is the same for any number.
    runTasks(count + 1, [&](std::size_t i) { solveNode(i, count, choking, solve); });
    detail::limitMonotone(nodes_, spacing_, &Node::flux, &Node::fluxSlope); // monotone in u
  }

  // The weighted geometric mean of columns that share the u nodes: ln Phi blended and dPhi/du its
  // exact derivative (at u = 0, where Phi = 0, ln dPhi/du blended: Phi ~ u dPhi/du there).
  explicit Column(const std::vector<std::pair<const Column *, double>> &parts) { blend(parts); }

  // The blend of `parts` (anew: other weights of the same columns), in this column's storage.
  void blend(const std::vector<std::pair<const Column *, double>> &parts) {
    choking_ = parts.front().first->choking_;
    spacing_ = parts.front().first->spacing_;
    chokeRootRate_ = 0.0;
    slopesBuilt_ = false;
    const std::size_t count = parts.front().first->nodes_.size();
    nodes_.assign(count, Node{});
    machIn_.assign(count, 0.0);
    machOut_.assign(count, 0.0);
    const auto geometric = [&](const auto &value) {
      double logSum = 0.0;
      for (const auto &[column, weight] : parts) {
        const double v = value(*column);
        if (!(v > 0.0)) {
          return 0.0;
        }
        logSum += weight * std::log(v);
      }
      return std::exp(logSum);
    };
    const auto linear = [&](const auto &value) {
      double sum = 0.0;
      for (const auto &[column, weight] : parts) {
        sum += weight * value(*column);
      }
      return sum;
    };
    for (const auto &part : parts) {
      if (part.first->nodes_.size() != count) {
        throw Error("real-gas conduit characteristic: blended tables differ in their intervals");
      }
    }
    chokeRoot_ = linear([](const Column &c) { return c.chokeRoot_; });
    chokeRootSlope_ = geometric([](const Column &c) { return c.chokeRootSlope_; });
    choking_.massFlux = geometric([](const Column &c) { return c.choking_.massFlux; });
    choking_.inletMach = linear([](const Column &c) { return c.choking_.inletMach; });
    choking_.exitMach = linear([](const Column &c) { return c.choking_.exitMach; });
    choking_.backPressureRatio = 1.0 - chokeRoot_ * chokeRoot_;
    for (std::size_t i = 0; i < count; ++i) {
      Node &node = nodes_[i];
      machIn_[i] = linear([i](const Column &c) { return c.machIn_[i]; });
      machOut_[i] = linear([i](const Column &c) { return c.machOut_[i]; });
      if (i == 0) {
        node.fluxSlope = geometric([](const Column &c) { return c.nodes_[0].fluxSlope; });
        continue;
      }
      node.flux = geometric([i](const Column &c) { return c.nodes_[i].flux; });
      node.fluxSlope =
          node.flux * linear([i](const Column &c) { return c.nodes_[i].fluxSlope / c.nodes_[i].flux; });
    }
    detail::limitMonotone(nodes_, spacing_, &Node::flux, &Node::fluxSlope); // monotone in u
  }

  [[nodiscard]] const ConduitChoking &choking() const { return choking_; }
  [[nodiscard]] double chokeRoot() const { return chokeRoot_; }
  [[nodiscard]] double chokeRootSlope() const { return chokeRootSlope_; }
  [[nodiscard]] double chokeRootRate() const { return chokeRootRate_; }
  [[nodiscard]] bool hasNonIdealitySlopes() const { return slopesBuilt_; }
  [[nodiscard]] double spacing() const { return spacing_; }
  [[nodiscard]] std::size_t intervals() const { return nodes_.size() - 1; }
  [[nodiscard]] const Node &node(std::size_t i) const { return nodes_[i]; }

  // d/dv at fixed u by central differences of the columns at v -/+ dv (a, b), or one-sided at
  // v = 0 from this one and those at dv, 2 dv (a = nullptr): every column shares the u nodes.
  void setNonIdealitySlopes(const Column *a, const Column &b, const Column &c, double dv) {
    const auto slopeOf = [&](double own, double first, double second, double previous) {
      return a != nullptr ? (first - previous) / (2.0 * dv)
                          : (-3.0 * own + 4.0 * first - second) / (2.0 * dv);
    };
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      Node &n = nodes_[i];
      const double previousFlux = a != nullptr ? a->nodes_[i].flux : 0.0;
      const double previousRate = a != nullptr ? a->nodes_[i].fluxSlope : 0.0;
      n.slope = slopeOf(n.flux, b.nodes_[i].flux, c.nodes_[i].flux, previousFlux);
      n.slopeRate = slopeOf(n.fluxSlope, b.nodes_[i].fluxSlope, c.nodes_[i].fluxSlope, previousRate);
    }
    chokeRootRate_ = slopeOf(chokeRoot_, b.chokeRoot_, c.chokeRoot_, a != nullptr ? a->chokeRoot_ : 0.0);
    slopesBuilt_ = true;
  }

  // Phi, dPhi/du, D, dD/du at u in interval i with local coordinate t.
  void at(std::size_t i, const Hermite &basis, double &flux, double &fluxRate, double &slope,
          double &slopeRate) const {
    const Node &a = nodes_[i];
    const Node &b = nodes_[i + 1];
    flux = basis.value(a.flux, a.fluxSlope, b.flux, b.fluxSlope);
    fluxRate = basis.slope(a.flux, a.fluxSlope, b.flux, b.fluxSlope);
    slope = basis.value(a.slope, a.slopeRate, b.slope, b.slopeRate);
    slopeRate = basis.slope(a.slope, a.slopeRate, b.slope, b.slopeRate);
  }

  // Phi and D alone (the right-hand side's hot path).
  void values(std::size_t i, const HermiteValue &basis, double &flux, double &slope) const {
    const Node &a = nodes_[i];
    const Node &b = nodes_[i + 1];
    flux = basis.value(a.flux, a.fluxSlope, b.flux, b.fluxSlope);
    slope = basis.value(a.slope, a.slopeRate, b.slope, b.slopeRate);
  }

  // Mach numbers linear between nodes (observers only).
  void machNumbers(std::size_t i, double t, double &machIn, double &machOut) const {
    machIn = (1.0 - t) * machIn_[i] + t * machIn_[i + 1];
    machOut = (1.0 - t) * machOut_[i] + t * machOut_[i + 1];
  }

private:
  void solveNode(std::size_t i, std::size_t count, const ConduitChoking &choking,
                 const std::function<ConduitSolution(double)> &solve) {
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
  [[nodiscard]] double rootAt(double u) const { return chokeRoot_ * u * (2.0 - u); }
  [[nodiscard]] double rootRate(double u) const { return 2.0 * chokeRoot_ * (1.0 - u); } // ds/du

  ConduitChoking choking_;
  double chokeRoot_ = 0.0;      // s_c
  double chokeRootSlope_ = 0.0; // dPhi/ds just above the choking back pressure
  double chokeRootRate_ = 0.0;  // ds_c/dv
  double spacing_ = 1.0;        // in u
  bool slopesBuilt_ = false;
  std::vector<Node> nodes_;
  std::vector<double> machIn_;
  std::vector<double> machOut_;
};

RealGasCharacteristic::RealGasCharacteristic(const ConduitGeometry &geometry,
                                             std::shared_ptr<const EquationOfState> eos, FlowMode mode,
                                             double spacing, int intervals)
    : geometry_(geometry), eos_(std::move(eos)), mode_(mode), closed_(geometry.closed()),
      intervals_(intervals), spacing_(spacing), inverseSpacing_(1.0 / spacing),
      nodeSpacing_(1.0 / static_cast<double>(intervals)) {
  if (!eos_) {
    throw Error("real-gas conduit characteristic: no equation of state");
  }
  if (!(spacing > 0.0 && spacing <= 1.0) || intervals < 8) {
    throw Error(
        "real-gas conduit characteristic: the spacing must be in (0, 1] and >= 8 intervals are needed");
  }
}

RealGasCharacteristic::RealGasCharacteristic(const ConduitGeometry &geometry, std::vector<Corner> corners)
    : geometry_(geometry), eos_(firstCorner(corners).eos_), mode_(firstCorner(corners).mode_),
      closed_(geometry.closed()), intervals_(firstCorner(corners).intervals_),
      spacing_(firstCorner(corners).spacing_), inverseSpacing_(firstCorner(corners).inverseSpacing_),
      nodeSpacing_(firstCorner(corners).nodeSpacing_), corners_(std::move(corners)) {
  for (const auto &[table, weight] : corners_) {
    if (!table || table->intervals_ != intervals_ || table->spacing_ != spacing_ || table->eos_ != eos_ ||
        table->mode_ != mode_ || !table->corners_.empty() || !(weight >= 0.0)) {
      throw Error("real-gas conduit characteristic: a blend takes tables built from the duct ODE that share "
                  "EOS, mode, spacing and intervals, with weights >= 0");
    }
  }
  if (!blendWeights(corners_)) {
    throw Error("real-gas conduit characteristic: the blend's weights must sum to 1");
  }
}

bool RealGasCharacteristic::blendWeights(const std::vector<Corner> &corners) {
  double sum = 0.0;
  for (const auto &corner : corners) {
    if (!(corner.second >= 0.0)) {
      return false;
    }
    sum += corner.second;
  }
  return std::abs(sum - 1.0) <= 1e-12;
}

RealGasCharacteristic::~RealGasCharacteristic() = default;

const RealGasCharacteristic &RealGasCharacteristic::firstCorner(const std::vector<Corner> &corners) {
  if (corners.empty() || !corners.front().first) {
    throw Error("real-gas conduit characteristic: a blend needs at least one table");
  }
  return *corners.front().first;
}

int RealGasCharacteristic::builtColumns() const {
  int built = 0;
  for (std::size_t j = 0; j < columns_.size(); ++j) {
    built += columns_[j] != nullptr && stale_[j] == 0 ? 1 : 0;
  }
  return built;
}

bool RealGasCharacteristic::reweight(const ConduitGeometry &geometry, const std::vector<Corner> &corners) {
  if (corners_.empty() || corners.size() != corners_.size()) {
    return false;
  }
  for (std::size_t k = 0; k < corners.size(); ++k) {
    if (corners[k].first != corners_[k].first) {
      return false;
    }
  }
  if (!blendWeights(corners)) {
    return false;
  }
  geometry_ = geometry;
  closed_ = geometry.closed();
  corners_ = corners;
  std::fill(ready_.begin(), ready_.end(), nullptr);
  std::fill(stale_.begin(), stale_.end(), 1);
  return true;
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
                        numberText(nonIdeality) + " below its largest density");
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
    stale_.resize(j + 1, 0);
  }
  auto &slot = columns_[j];
  if ((!slot || stale_[j] != 0) && !corners_.empty()) {
    std::vector<std::pair<const Column *, double>> parts;
    parts.reserve(corners_.size());
    for (const auto &[table, weight] : corners_) {
      parts.emplace_back(&table->values(j), weight);
    }
    if (slot) {
      slot->blend(parts);
    } else {
      slot = std::make_unique<Column>(parts);
    }
    stale_[j] = 0;
  }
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
      slot = std::make_unique<Column>(
          conduit.choking(), [&](double r) { return conduit.solve(r); }, intervals_);
    }
  }
  return *slot;
}

void RealGasCharacteristic::buildMissing(std::size_t j) const {
  // The value columns that column(j) and column(j + 1) read, in the order they would read them
  // (so that a failure is the one they would have met first): column j's own, then its
  // neighbours' for dPhi/dv; column j + 1's neighbour above.
  std::vector<std::size_t> needed;
  if (!ready(j)) {
    if (j == 0) {
      needed.insert(needed.end(), {0, 1, 2});
    } else {
      needed.insert(needed.end(), {j, j - 1, j + 1});
    }
  }
  if (!ready(j + 1)) {
    needed.insert(needed.end(), {j + 1, j, j + 2});
  }
  // Those built from the duct ODE: this table's, or each corner's of a blend.
  std::vector<const RealGasCharacteristic *> tables;
  if (corners_.empty()) {
    tables.push_back(this);
  } else {
    for (const auto &corner : corners_) {
      tables.push_back(corner.first.get());
    }
  }
  std::vector<std::pair<const RealGasCharacteristic *, std::size_t>> missing;
  for (const std::size_t k : needed) {
    for (const RealGasCharacteristic *table : tables) {
      const bool built = k < table->columns_.size() && table->columns_[k] != nullptr;
      const std::pair<const RealGasCharacteristic *, std::size_t> entry{table, k};
      if (!built && std::find(missing.begin(), missing.end(), entry) == missing.end()) {
        missing.push_back(entry);
      }
    }
  }
  if (missing.size() < 2) {
    return; // nothing to build together
  }
  // Each task writes only its own column's slot: the slots exist before they start.
  for (const auto &[table, k] : missing) {
    if (k >= table->columns_.size()) {
      table->columns_.resize(k + 1);
      table->stale_.resize(k + 1, 0);
    }
  }
  // A failure stops the evaluation where reading the columns one by one would have stopped: the
  // columns after the first that failed, built alongside it, are dropped again (nothing refers to
  // them yet), so that the table holds what it held before and its failure is the same one.
  std::vector<std::exception_ptr> failures(missing.size());
  runTasks(missing.size(), [&](std::size_t i) {
    try {
      (void)missing[i].first->values(missing[i].second);
    } catch (...) {
      failures[i] = std::current_exception();
    }
  });
  const auto failed = std::find_if(failures.begin(), failures.end(),
                                   [](const std::exception_ptr &e) { return e != nullptr; });
  if (failed != failures.end()) {
    for (auto i = static_cast<std::size_t>(failed - failures.begin()) + 1; i < missing.size(); ++i) {
      missing[i].first->columns_[missing[i].second].reset();
    }
    std::rethrow_exception(*failed);
  }
}

const RealGasCharacteristic::Column &RealGasCharacteristic::buildColumn(std::size_t j) const {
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
  if (j >= ready_.size()) {
    ready_.resize(j + 1, nullptr);
  }
  ready_[j] = &c;
  return c;
}

// Phi(r, v) = F(u(r, v), v) with u = 1 - sqrt(1 - s/s_c(v)): along u = const the choking point
// stays at u = 1, so F is smooth in v even where Phi has its choking kink in r. F and s_c are
// cubic Hermite in v between columns j and j + 1.
RealGasCharacteristic::Evaluation RealGasCharacteristic::locate(double r, double v) const {
  Evaluation e;
  const double position = std::max(v, 0.0) * inverseSpacing_;
  e.column = static_cast<std::size_t>(position);
  const auto [pairA, pairB] = columnPair(e.column);
  const Column &a = *pairA;
  const Column &b = *pairB;
  const Hermite across(position - static_cast<double>(e.column), spacing_);
  e.weight = position - static_cast<double>(e.column);
  const double chokeRoot = across.value(a.chokeRoot(), a.chokeRootRate(), b.chokeRoot(), b.chokeRootRate());
  const double chokeRootRate =
      across.slope(a.chokeRoot(), a.chokeRootRate(), b.chokeRoot(), b.chokeRootRate());
  const double s = std::sqrt(1.0 - r);
  const std::size_t last = a.intervals();
  const double remaining = std::sqrt(std::max(1.0 - s / chokeRoot, 0.0)); // 1 - u
  e.choked = !(remaining > 0.0);
  const double positionU = (1.0 - remaining) * static_cast<double>(last);
  e.node = std::min(static_cast<std::size_t>(positionU), last - 1);
  e.local = positionU - static_cast<double>(e.node);
  const Hermite along(e.local, a.spacing());
  double fluxA = 0.0, rateA = 0.0, slopeA = 0.0, slopeRateA = 0.0;
  double fluxB = 0.0, rateB = 0.0, slopeB = 0.0, slopeRateB = 0.0;
  a.at(e.node, along, fluxA, rateA, slopeA, slopeRateA);
  b.at(e.node, along, fluxB, rateB, slopeB, slopeRateB);
  e.flux.massFlux = across.value(fluxA, slopeA, fluxB, slopeB);
  const double fluxRate = across.value(rateA, slopeRateA, rateB, slopeRateB); // dF/du
  const double fluxV = across.slope(fluxA, slopeA, fluxB, slopeB);            // dF/dv at fixed u
  // dPhi/ds = F_u / (ds/du); next to choking both vanish: the columns' exact limit there.
  const bool nearChoke = remaining <= 1e-6;
  const double rootSlope = nearChoke ? (1.0 - e.weight) * a.chokeRootSlope() + e.weight * b.chokeRootSlope()
                                     : std::max(fluxRate / (2.0 * chokeRoot * remaining), 0.0);
  e.flux.massFluxSlope = e.choked ? 0.0 : -rootSlope / (2.0 * s);
  // dPhi/dv = F_v + F_u du/ds_c ds_c/dv with F_u du/ds_c = -(dPhi/ds) s/s_c.
  e.flux.massFluxNonIdealitySlope = fluxV - (e.choked ? 0.0 : rootSlope * s / chokeRoot * chokeRootRate);
  return e;
}

double RealGasCharacteristic::massFlux(double backPressureRatio, double nonIdeality) const {
  if (!(backPressureRatio < 1.0) || closed_) {
    if (std::isnan(backPressureRatio)) {
      throw SolverError("conduit: back pressure ratio Pb/P0 is NaN");
    }
    return 0.0;
  }
  // locate() without the derivatives.
  const double position = std::max(nonIdeality, 0.0) * inverseSpacing_;
  const auto j = static_cast<std::size_t>(position);
  const auto [pairA, pairB] = columnPair(j);
  const Column &a = *pairA;
  const Column &b = *pairB;
  const HermiteValue across(position - static_cast<double>(j), spacing_);
  const double chokeRoot = across.value(a.chokeRoot(), a.chokeRootRate(), b.chokeRoot(), b.chokeRootRate());
  const double s = std::sqrt(1.0 - std::max(backPressureRatio, 0.0));
  const auto last = static_cast<std::size_t>(intervals_); // a.intervals(), without its loads
  if (s >= chokeRoot) {
    // Choked: u = 1, the columns' last nodes. The interpolation below gives exactly these there,
    // and where s is just below s_c but s / s_c rounds to 1, it gives them too.
    return across.value(a.node(last).flux, a.node(last).slope, b.node(last).flux, b.node(last).slope);
  }
  const double positionU = (1.0 - std::sqrt(std::max(1.0 - s / chokeRoot, 0.0))) * static_cast<double>(last);
  const std::size_t i = std::min(static_cast<std::size_t>(positionU), last - 1);
  const HermiteValue along(positionU - static_cast<double>(i), nodeSpacing_);
  double fluxA = 0.0, slopeA = 0.0, fluxB = 0.0, slopeB = 0.0;
  a.values(i, along, fluxA, slopeA);
  b.values(i, along, fluxB, slopeB);
  return across.value(fluxA, slopeA, fluxB, slopeB);
}

RealGasCharacteristic::Flux RealGasCharacteristic::evaluateFlux(double backPressureRatio,
                                                                double nonIdeality) const {
  if (closed_ || !(backPressureRatio < 1.0)) {
    if (std::isnan(backPressureRatio)) {
      throw SolverError("conduit: back pressure ratio Pb/P0 is NaN");
    }
    return {};
  }
  return locate(std::max(backPressureRatio, 0.0), nonIdeality).flux;
}

ConduitSolution RealGasCharacteristic::evaluate(double backPressureRatio, double nonIdeality) const {
  ConduitSolution out;
  if (closed_ || !(backPressureRatio < 1.0)) {
    if (std::isnan(backPressureRatio)) {
      throw SolverError("conduit: back pressure ratio Pb/P0 is NaN");
    }
    return out;
  }
  const double r = std::max(backPressureRatio, 0.0);
  const Evaluation e = locate(r, nonIdeality);
  const Column &a = column(e.column);
  const Column &b = column(e.column + 1);
  out.massFlux = e.flux.massFlux;
  out.massFluxSlope = e.flux.massFluxSlope;
  out.massFluxRootSlope = -2.0 * std::sqrt(1.0 - r) * e.flux.massFluxSlope;
  out.choked = e.choked;
  double inA = 0.0, outA = 0.0, inB = 0.0, outB = 0.0;
  a.machNumbers(e.node, e.local, inA, outA);
  b.machNumbers(e.node, e.local, inB, outB);
  out.machIn = (1.0 - e.weight) * inA + e.weight * inB;
  out.machOut = (1.0 - e.weight) * outA + e.weight * outB;
  out.exitPressureRatio =
      e.choked ? (1.0 - e.weight) * a.choking().backPressureRatio + e.weight * b.choking().backPressureRatio
               : r;
  return out;
}

} // namespace blast::gas
