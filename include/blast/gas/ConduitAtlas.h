#pragma once
// Shared dimensionless characteristics of ducts with friction and a linear area change. Their flux
// Phi(Pb/P0) depends on the geometry only through fL/D and A_out/A_in (the influence-coefficient
// ODE in x/L), so a crack's characteristic is interpolated between tables at the nodes of a grid
// in (ln fL/D, ln A_out/A_in), built once on first use and shared by every conduit of the network:
// a geometry update then costs a table fill from four node tables instead of ~128 ODE root solves.
// ln Phi is interpolated bilinearly at equal table positions u (ConduitCharacteristic), so all
// corners choke together; the weights are >= 0, so the result stays monotone in Pb/P0. Error
// O(h^2): ~4e-5 of the choked flux at the default grid step 0.025.
#include "blast/gas/ConduitCharacteristic.h"
#include "blast/gas/ConduitGeometry.h"

#include <array>
#include <cstdint>
#include <memory>
#include <unordered_map>

namespace blast::gas {

class ConduitAtlas {
public:
  // logStep: the grid spacing in ln(fL/D) and ln(A_out/A_in).
  ConduitAtlas(double gamma, FlowMode mode, double logStep = 0.025);

  // Whether `geometry` is a duct the atlas serves (friction and area change, consistent mode).
  [[nodiscard]] bool serves(const ConduitGeometry &geometry) const;
  // The characteristic of `geometry` (served ducts only), interpolated from the grid's tables.
  [[nodiscard]] std::unique_ptr<ConduitCharacteristic> characteristic(const ConduitGeometry &geometry) const;

  // Phi(Pb/P0) of a served duct of friction parameter fL/D and area ratio A_out/A_in, blended
  // point by point like characteristic() (for solvers that vary fL/D, e.g. Reynolds friction).
  [[nodiscard]] ConduitSolution flux(double frictionParameter, double areaRatio,
                                     double backPressureRatio) const;

  [[nodiscard]] std::size_t nodeCount() const { return nodes_.size(); }
  [[nodiscard]] double gamma() const { return gamma_; }

private:
  struct Cell {
    std::array<const ConduitCharacteristic *, 4> corner;
    std::array<double, 4> weight;
  };
  [[nodiscard]] Cell cellOf(double frictionParameter, double areaRatio) const;
  [[nodiscard]] const ConduitCharacteristic &node(std::int64_t i, std::int64_t j) const;

  double gamma_;
  FlowMode mode_;
  double logStep_;
  mutable std::unordered_map<std::int64_t, std::unique_ptr<ConduitCharacteristic>> nodes_;
};

} // namespace blast::gas
