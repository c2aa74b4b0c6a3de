// Debris erosion (SolidSettings::erosionJacobian): a free fragment of one triangle whose area
// ratio det F falls to the threshold is removed at the end of the step. Its nodes stop, its faces
// leave the cracks and the contact surface, and its kinetic, strain and stored energy is booked as
// eroded, so that the energy balance stays closed. Debris colliding at hundreds of m/s in a
// crushed zone turns inside out within a few steps, which a three-node triangle cannot represent.
#include "blast/core/Error.h"
#include "blast/solid/ContactModel.h"
#include "blast/solid/SolidModel.h"

#include <algorithm>

namespace blast::solid {

bool SolidModel::isFreeDebris(std::size_t t) const {
  // Its own nodes only, and no edge still bonded: removing it changes no other triangle.
  for (int k = 0; k < 3; ++k) {
    if (topo_.nodeTriangles[topo_.triangles[t][k]].size() != 1) {
      return false;
    }
    const int e = topo_.triangleEdge[t][k];
    if (topo_.edgeTriangle[e][1] >= 0 &&
        (topo_.edgeInterface[e] < 0 || !interfaces_[topo_.edgeInterface[e]].separated)) {
      return false;
    }
  }
  return true;
}

void SolidModel::collectDebris() {
  for (std::size_t t = 0; t < topo_.triangles.size(); ++t) {
    if (eroded_[t] != 0) {
      continue;
    }
    const double J = planeJacobian(t);
    if (J > settings_.erosionJacobian) {
      continue;
    }
    if (isFreeDebris(t)) {
      if (std::find(debris_.begin(), debris_.end(), t) == debris_.end()) {
        debris_.push_back(t);
      }
    } else if (!(J > 0.0)) {
      throw SolverError(
          invertedMessage(t, J, " and is not free debris (erosion removes only a fragment of one triangle)"));
    }
  }
}

void SolidModel::erodeDebris() {
  // At the end of a step, a consistent state: whatever energy the removal takes (the debris'
  // kinetic and strain energy, its faces' penalty and contact energy) is booked as eroded.
  const double before = energies().residual();
  for (const std::size_t t : debris_) {
    eroded_[t] = 1;
    for (int k = 0; k < 3; ++k) {
      erodedNodes_.push_back(topo_.triangles[t][k]);
      const int face = topo_.edgeInterface[topo_.triangleEdge[t][k]];
      if (face >= 0) {
        interfaces_.handOver(static_cast<std::size_t>(face)); // the live side becomes free surface
      }
    }
  }
  debris_.clear();
  freezeErodedNodes();
  fragmentsDirty_ = false;
  updateFragments();
  updateContactSurface();
  updateTimeStep();
  computeForces(false);
  erodedEnergy_ += before - energies().residual();
}

void SolidModel::freezeErodedNodes() {
  for (const int n : erodedNodes_) {
    v_[2 * n] = v_[2 * n + 1] = 0.0;
    invMass_[2 * n] = invMass_[2 * n + 1] = 0.0;
  }
}

// ----------------------------------------------------------------------------------------------
// queries

} // namespace blast::solid
