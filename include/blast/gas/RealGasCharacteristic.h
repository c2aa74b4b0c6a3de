#pragma once
// A conduit's flux characteristic for a real gas, Phi(Pb/P0, v), tabulated so that the network
// right-hand side evaluates it in a few tens of nanoseconds. For an EOS with u = Cv T and P
// linear in T (every model of the registry) the isentrope and the duct equations in units of
// R T0 depend on the chamber density alone, not on T0; the chamber enters through its
// non-ideality v = ln Z0, Z = P/(rho R T) the compressibility factor: 0 for a perfect gas,
// ln(1 + a rho0^(b-1)) for Eq. (13), -ln(1 - b rho0) for Noble-Abel, increasing with rho0.
// Phi = mdot / (A_in rho0 sqrt(gamma R T0)) as for the perfect gas. (In v the flux is close to
// exponential: far smoother than in rho0.)
//
// Columns at v_j = j dv (j = 0 the perfect-gas solver) hold a table in Pb/P0 each, built on first
// use from RealGasConduit at the density where v = v_j (a conduit whose chamber stays near one
// state builds four). Each uses ConduitCharacteristic's abscissa u = 1 - sqrt(1 - s/s_c),
// s = sqrt(1 - Pb/P0), with exact flux slopes, Fritsch-Carlson limited cubic Hermite
// interpolation and the exact choked plateau at u = 1. All columns share the u nodes; dPhi/dv at
// fixed u comes from central differences of the neighbouring columns, and Phi and s_c are cubic
// Hermite in v between columns (error O(dv^3), <= 1e-5 at dv = 1/32). Interpolating at fixed u
// keeps the choking kink, which moves with v, exactly at u = 1.
#include "blast/gas/ConduitGeometry.h"
#include "blast/gas/ConduitSolver.h"
#include "blast/gas/EquationOfState.h"

#include <memory>
#include <utility>
#include <vector>

namespace blast::gas {

class RealGasCharacteristic {
public:
  // spacing dv in (0, 1], intervals >= 8 per column.
  RealGasCharacteristic(const ConduitGeometry &geometry, std::shared_ptr<const EquationOfState> eos,
                        FlowMode mode, double spacing = 1.0 / 32.0, int intervals = 128);
  // A characteristic blended from the tables of neighbouring ducts (nodes of a grid in ln fL/D,
  // ChamberNetwork): each column is the weighted geometric mean of theirs at equal u, ln Phi and
  // its slope alike, so that all choke together (u = 1) and a power law Phi ~ (fL/D)^n, the long
  // duct's n = -1/2, is blended exactly. Weights >= 0 summing to 1; the corners share one EOS,
  // mode, spacing and interval count, and build their columns as the blend needs them.
  using Corner = std::pair<std::shared_ptr<const RealGasCharacteristic>, double>;
  RealGasCharacteristic(const ConduitGeometry &geometry, std::vector<Corner> corners);
  ~RealGasCharacteristic();
  RealGasCharacteristic(const RealGasCharacteristic &) = delete;
  RealGasCharacteristic &operator=(const RealGasCharacteristic &) = delete;

  struct Flux {
    double massFlux = 0.0;
    double massFluxSlope = 0.0;            // dPhi/d(Pb/P0)
    double massFluxNonIdealitySlope = 0.0; // dPhi/dv
  };
  // r = Pb/P0 (r >= 1: no flow), v >= 0 the upstream chamber's nonIdeality().
  [[nodiscard]] Flux evaluateFlux(double backPressureRatio, double nonIdeality) const;
  [[nodiscard]] ConduitSolution evaluate(double backPressureRatio, double nonIdeality) const;
  // Phi alone: the network right-hand side's hot path.
  [[nodiscard]] double massFlux(double backPressureRatio, double nonIdeality) const;

  // v = ln(P / (rho R T)), clamped to >= 0 against round-off.
  [[nodiscard]] static double nonIdeality(double density, double temperature, double pressure,
                                          double gasConstant);
  // The chamber density whose non-ideality is v > 0 (kg/m^3).
  [[nodiscard]] double densityAt(double nonIdeality) const;

  [[nodiscard]] const ConduitGeometry &geometry() const { return geometry_; }
  [[nodiscard]] int builtColumns() const; // columns tabulated so far

  // A blend takes other weights of its own corner tables (a crack's fL/D moved within its grid
  // cell), as if built anew: its columns are blended again, in their storage, as they are next
  // needed (a crack update freed and allocated every column of each changed conduit). False, and
  // nothing changed, when these are not its corners or the weights are not >= 0 summing to 1.
  bool reweight(const ConduitGeometry &geometry, const std::vector<Corner> &corners);

private:
  class Column;
  struct Evaluation {
    Flux flux;
    bool choked = false;
    std::size_t column = 0; // between columns `column` and `column + 1`, at `weight` in [0, 1)
    double weight = 0.0;
    std::size_t node = 0; // in the u interval `node`, at `local` in [0, 1]
    double local = 0.0;
  };
  [[nodiscard]] static const RealGasCharacteristic &firstCorner(const std::vector<Corner> &corners);
  // Weights >= 0 summing to 1 (to 1e-12).
  [[nodiscard]] static bool blendWeights(const std::vector<Corner> &corners);
  [[nodiscard]] Column &values(std::size_t j) const; // column j with its flux table
  // ... and its dPhi/dv; inline, as the right-hand side's hot path finds its built columns here.
  [[nodiscard]] const Column &column(std::size_t j) const {
    return j < ready_.size() && ready_[j] != nullptr ? *ready_[j] : buildColumn(j);
  }
  [[nodiscard]] const Column &buildColumn(std::size_t j) const;
  [[nodiscard]] bool ready(std::size_t j) const { return j < ready_.size() && ready_[j] != nullptr; }
  // Columns j and j + 1, as an evaluation between them reads them. The tables built from the duct
  // ODE that they need and lack (their own, or a blend's corners', at j - 1 to j + 2) are built
  // first, at once, as tasks on OpenMP's threads: each such table's choking solve runs alone,
  // which left the other thread idle for two fifths of a column's build.
  [[nodiscard]] std::pair<const Column *, const Column *> columnPair(std::size_t j) const {
    if (!ready(j) || !ready(j + 1)) {
      buildMissing(j);
    }
    return {&column(j), &column(j + 1)};
  }
  void buildMissing(std::size_t j) const;
  [[nodiscard]] Evaluation locate(double r, double v) const;

  ConduitGeometry geometry_;
  std::shared_ptr<const EquationOfState> eos_;
  FlowMode mode_;
  bool closed_;
  int intervals_;
  double spacing_; // dv
  double inverseSpacing_;
  double nodeSpacing_;          // in u: 1 / intervals, each column's
  std::vector<Corner> corners_; // a blend's tables (empty: columns built from the duct ODE)
  mutable std::vector<std::unique_ptr<Column>> columns_;
  mutable std::vector<const Column *> ready_; // columns_ whose dPhi/dv is built, by index
  mutable std::vector<char> stale_;           // a blend's columns_ of weights before reweight
};

} // namespace blast::gas
