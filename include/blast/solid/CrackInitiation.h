#pragma once
// Which intact inner edges of the mesh fail now (an interface is inserted there), by the Cauchy
// stresses of the triangles around them: Rankine's maximum tensile stress, in one of two ways.
//   principal stress (default, pure mode I): a triangle whose larger principal stress sigma_1
//     (of the stress averaged over each edge's two triangles) reaches f_t opens its edge best
//     aligned with sigma_1's direction, the one of largest t_n / sigma_1; an edge already open
//     there relieves it and no second edge opens;
//   edge traction (or any model with a shear strength): every edge whose averaged traction
//     fails RankineCriterion, (t_n / f_t)^2 + (t_s / s)^2 >= 1 (Camacho & Ortiz 1996).
// Triangles below both bounds (sigma_1 < f_t, and max shear < s / sqrt 2 in mixed mode) cannot
// fail an edge and are skipped.
#include "blast/solid/MeshEdges.h"
#include "blast/solid/RankineCriterion.h"
#include "blast/solid/SolidSettings.h"

#include <array>
#include <span>
#include <vector>

namespace blast::solid {

class CrackInitiation {
public:
  explicit CrackInitiation(const FractureSettings &settings);

  // The edges to fail, each once, in triangle order. `stress` is the Cauchy xx, yy, xy per
  // triangle, `positions` the nodes' (x0, y0, x1, ...). `flagged` is scratch (one per triangle).
  [[nodiscard]] std::vector<int> failingEdges(const MeshEdges &edges,
                                              std::span<const std::array<double, 3>> stress,
                                              std::span<const double> positions, int threads,
                                              std::vector<char> &flagged) const;

private:
  double tensileStrength_;
  double shearStrength_;
  bool principal_;
  RankineCriterion criterion_;
};

} // namespace blast::solid
