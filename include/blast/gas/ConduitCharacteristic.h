#pragma once
// A conduit's flux characteristic Phi(Pb/P0), tabulated once from solveConduit so that the
// network right-hand side evaluates it in a few tens of nanoseconds. With s = sqrt(1 - Pb/P0)
// (Phi ~ s near Pb = P0) and s_c its choking value, the table is uniform in
// u = 1 - sqrt(1 - s/s_c) over the subsonic range: near Pb = P0 it is uniform in s, and near
// choking it resolves the square-root behaviour of M1 in conduits choked at their inlet.
// Monotone cubic Hermite interpolation (exact flux slopes, Fritsch-Carlson limited); exact
// closed-form values on the choked plateau.
#include "blast/gas/ConduitGeometry.h"
#include "blast/gas/ConduitSolver.h"

#include <array>
#include <memory>
#include <vector>

namespace blast::gas {

class ConduitCharacteristic {
public:
  // intervals: number of table intervals on [0, s_choke] (>= 8).
  ConduitCharacteristic(const ConduitGeometry &geometry, double gamma, FlowMode mode, int intervals = 128);

  // The characteristic of `geometry` blended from tables of the same size: ln Phi, ln s_c and the
  // Mach numbers weighted at equal table positions u (so that all of them choke together).
  // weights >= 0, summing to 1 (ConduitAtlas).
  [[nodiscard]] static std::unique_ptr<ConduitCharacteristic>
  blended(const ConduitGeometry &geometry, const std::array<const ConduitCharacteristic *, 4> &tables,
          const std::array<double, 4> &weights);

  [[nodiscard]] ConduitSolution evaluate(double backPressureRatio) const;
  // Only Phi and dPhi/d(Pb/P0): the network right-hand side's hot path (no Mach numbers).
  struct Flux {
    double massFlux = 0.0;
    double massFluxSlope = 0.0;
  };
  [[nodiscard]] Flux evaluateFlux(double backPressureRatio) const;

  [[nodiscard]] const ConduitGeometry &geometry() const { return geometry_; }
  [[nodiscard]] double gamma() const { return gamma_; }
  [[nodiscard]] FlowMode mode() const { return mode_; }
  [[nodiscard]] const ConduitChoking &choking() const { return choking_; }

private:
  struct Unfilled {};
  ConduitCharacteristic(Unfilled /*tag*/, const ConduitGeometry &geometry, double gamma, FlowMode mode)
      : geometry_(geometry), gamma_(gamma), mode_(mode) {}
  struct Node {
    double massFlux;
    double massFluxSlope; // dPhi/du
    double machIn;
    double machInSlope;
    double machOut;
    double machOutSlope;
  };
  [[nodiscard]] ConduitSolution chokedState(double backPressureRatio) const;

  ConduitGeometry geometry_;
  double gamma_;
  FlowMode mode_;
  bool closed_ = false;
  ConduitChoking choking_;
  double chokeRoot_ = 0.0;      // s_c
  double chokeRootSlope_ = 0.0; // dPhi/ds just above the choking back pressure
  double spacing_ = 1.0;        // table step in u
  std::vector<Node> nodes_;
  // ln Phi'(0), then ln Phi at the other nodes: tables built from the duct (blends leave it empty).
  std::vector<double> logFlux_;
};

} // namespace blast::gas
