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

void ContactModel::computeFaceGeometry(std::span<const double> positions,
                                       std::vector<FaceGeometry> &faceGeometry) const {
  faceGeometry.resize(faces_.size());
  const auto faceCount = static_cast<long>(faces_.size());
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) num_threads(threadsFor(faces_.size(), 4096))
#endif
  for (long f = 0; f < faceCount; ++f) {
    const Face &face = faces_[static_cast<std::size_t>(f)];
    const Vec2 a = at(positions, face[0]);
    const Vec2 b = at(positions, face[1]);
    const double length = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y));
    faceGeometry[static_cast<std::size_t>(f)] = FaceGeometry{a.x, a.y, b.x - a.x, b.y - a.y, length};
  }
}

ContactModel::NodeShare ContactModel::nodeShare(std::size_t slot, std::span<const FaceGeometry> faceGeometry,
                                                std::span<const double> positions, bool bySlot) const {
  // The node's own faces in increasing face order (nodeFaces_): the order in which a loop over the
  // faces adds them, so that the sums do not depend on the threads or on which pass asks.
  const int node = surfaceNodes_[slot];
  const auto radius = [&](int n) {
    const auto k = bySlot ? static_cast<std::size_t>(nodeSlot_[static_cast<std::size_t>(n)])
                          : static_cast<std::size_t>(n);
    return std::max(positions[2 * k], 0.0);
  };
  const double own = parameters_.axisymmetric ? radius(node) : 0.0; // m
  NodeShare share;
  for (int k = nodeFaceStart_[slot]; k < nodeFaceStart_[slot + 1]; ++k) {
    const int f = nodeFaces_[static_cast<std::size_t>(k)];
    const Face &face = faces_[static_cast<std::size_t>(f)];
    const double length = faceGeometry[static_cast<std::size_t>(f)].length;
    if (parameters_.axisymmetric) {
      // Ring area of the half face next to the node: 2 pi (L/2) (mean radius of that half).
      const double other = radius(face[0] == node ? face[1] : face[0]);
      share.tributary += std::numbers::pi * length * (3.0 * own + other) / 4.0;
    } else {
      share.tributary += 0.5 * length;
    }
    share.shortestFace = std::min(share.shortestFace, length);
  }
  return share;
}

std::vector<ContactModel::NodeShare> ContactModel::nodeShares(std::span<const double> positions) const {
  std::vector<FaceGeometry> faceGeometry;
  computeFaceGeometry(positions, faceGeometry);
  std::vector<NodeShare> shares(surfaceNodes_.size());
  const auto slotCount = static_cast<long>(surfaceNodes_.size());
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) num_threads(threadsFor(surfaceNodes_.size(), 4096))
#endif
  for (long s = 0; s < slotCount; ++s) {
    shares[static_cast<std::size_t>(s)] =
        nodeShare(static_cast<std::size_t>(s), faceGeometry, positions, false);
  }
  return shares;
}

double ContactModel::nodeStiffnessBound(const NodeShare &share) const {
  if (!(share.shortestFace > 0.0) || !std::isfinite(share.shortestFace)) {
    return 0.0;
  }
  return 4.0 * parameters_.penaltyStiffness * share.tributary / share.shortestFace;
}

double ContactModel::maxNodalStiffness() const {
  // At the last call's positions: its face geometry, and the nodes' positions it kept.
  if (!geometryCurrent_) {
    return 0.0;
  }
  double k = 0.0;
  for (std::size_t slot = 0; slot < surfaceNodes_.size(); ++slot) {
    k = std::max(k, nodeStiffnessBound(nodeShare(slot, faceGeometry_, previousPositions_, true)));
  }
  return k;
}

double ContactModel::maxNodalStiffness(std::span<const double> positions) const {
  if (positions.size() < 2 * nodeCount_) {
    throw Error("contact: positions need 2 values per node");
  }
  double k = 0.0;
  for (const NodeShare &share : nodeShares(positions)) {
    k = std::max(k, nodeStiffnessBound(share));
  }
  return k;
}

void ContactModel::addNodalStiffness(std::span<const double> positions, std::span<double> rowBound) const {
  if (positions.size() < 2 * nodeCount_ || rowBound.size() < nodeCount_) {
    throw Error("contact: positions need 2 values and the row bounds 1 value per node");
  }
  const auto shares = nodeShares(positions);
  for (std::size_t slot = 0; slot < surfaceNodes_.size(); ++slot) {
    rowBound[static_cast<std::size_t>(surfaceNodes_[slot])] += nodeStiffnessBound(shares[slot]);
  }
}

} // namespace blast::solid
