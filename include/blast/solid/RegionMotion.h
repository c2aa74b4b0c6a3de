#pragma once
// The motion of the named regions of a mesh (its 2D physical groups: a gun and its bullet): each
// region's mass, kinetic energy, and the mass-weighted mean velocity and displacement of its
// nodes. A node that triangles of several regions share counts in each with the share of its
// triangles that lie there, so that the regions' masses and energies add up to the body's.
// Masses are the solid's lumped ones (per metre of thickness in plane strain, rings in
// axisymmetry).
#include "blast/solid/SolidModel.h"

#include <array>
#include <string>
#include <vector>

namespace blast::solid {

struct RegionMotion {
  std::string name;
  double mass = 0.0;                    // kg
  double kineticEnergy = 0.0;           // J
  std::array<double, 2> velocity{};     // m/s, mass-weighted mean
  std::array<double, 2> displacement{}; // m, mass-weighted mean of x - X
};

// One entry per named region of the mesh, in the mesh's group order; triangles of no region and
// eroded debris are left out.
std::vector<RegionMotion> regionMotions(const SolidModel &model);

} // namespace blast::solid
