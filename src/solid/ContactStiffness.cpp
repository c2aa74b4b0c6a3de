// The contact's stiffness for the stable step: each surface node's tributary length (or ring area)
// and shortest own face, and the Gershgorin bound 4 k_n on its penalty springs (StableTimeStep.h).
#include "ContactGeometry.h"
#include "blast/solid/ContactModel.h"

#include <blast/core/Error.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace blast::solid {

using namespace contact;

void ContactModel::computeTributary(std::span<const double> positions, std::vector<double> &tributary,
                                    std::vector<double> &shortestFace,
                                    std::vector<FaceGeometry> *geometry) const {
  std::fill(tributary.begin(), tributary.end(), 0.0);
  std::fill(shortestFace.begin(), shortestFace.end(), std::numeric_limits<double>::infinity());
  if (geometry != nullptr) {
    geometry->resize(faces_.size());
  }
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const Face &face = faces_[f];
    const Vec2 a = at(positions, face[0]);
    const Vec2 b = at(positions, face[1]);
    const double length = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y));
    if (geometry != nullptr) {
      (*geometry)[f] = FaceGeometry{a.x, a.y, b.x - a.x, b.y - a.y, length};
    }
    const auto slotA = static_cast<std::size_t>(nodeSlot_[static_cast<std::size_t>(face[0])]);
    const auto slotB = static_cast<std::size_t>(nodeSlot_[static_cast<std::size_t>(face[1])]);
    if (parameters_.axisymmetric) {
      // Ring area of the half face next to each node: 2 pi (L/2) (mean radius of that half).
      const double ra = std::max(a.x, 0.0);
      const double rb = std::max(b.x, 0.0);
      tributary[slotA] += std::numbers::pi * length * (3.0 * ra + rb) / 4.0;
      tributary[slotB] += std::numbers::pi * length * (3.0 * rb + ra) / 4.0;
    } else {
      tributary[slotA] += 0.5 * length;
      tributary[slotB] += 0.5 * length;
    }
    shortestFace[slotA] = std::min(shortestFace[slotA], length);
    shortestFace[slotB] = std::min(shortestFace[slotB], length);
  }
}

double ContactModel::nodeStiffnessBound(std::size_t slot, std::span<const double> tributary,
                                        std::span<const double> shortestFace) const {
  if (!(shortestFace[slot] > 0.0) || !std::isfinite(shortestFace[slot])) {
    return 0.0;
  }
  return 4.0 * parameters_.penaltyStiffness * tributary[slot] / shortestFace[slot];
}

double ContactModel::maxNodalStiffness() const {
  double k = 0.0;
  for (std::size_t slot = 0; slot < tributary_.size(); ++slot) {
    k = std::max(k, nodeStiffnessBound(slot, tributary_, shortestFace_));
  }
  return k;
}

double ContactModel::maxNodalStiffness(std::span<const double> positions) const {
  if (positions.size() < 2 * nodeCount_) {
    throw Error("contact: positions need 2 values per node");
  }
  std::vector<double> tributary(surfaceNodes_.size());
  std::vector<double> shortest(surfaceNodes_.size());
  computeTributary(positions, tributary, shortest);
  double k = 0.0;
  for (std::size_t slot = 0; slot < surfaceNodes_.size(); ++slot) {
    k = std::max(k, nodeStiffnessBound(slot, tributary, shortest));
  }
  return k;
}

void ContactModel::addNodalStiffness(std::span<const double> positions, std::span<double> rowBound) const {
  if (positions.size() < 2 * nodeCount_ || rowBound.size() < nodeCount_) {
    throw Error("contact: positions need 2 values and the row bounds 1 value per node");
  }
  std::vector<double> tributary(surfaceNodes_.size());
  std::vector<double> shortest(surfaceNodes_.size());
  computeTributary(positions, tributary, shortest);
  for (std::size_t slot = 0; slot < surfaceNodes_.size(); ++slot) {
    rowBound[static_cast<std::size_t>(surfaceNodes_[slot])] += nodeStiffnessBound(slot, tributary, shortest);
  }
}

} // namespace blast::solid
