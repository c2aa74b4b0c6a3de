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
  std::vector<FaceGeometry> local;
  std::vector<FaceGeometry> &faceGeometry = geometry != nullptr ? *geometry : local;
  faceGeometry.resize(faces_.size());
  const auto faceCount = static_cast<long>(faces_.size());
  const auto slotCount = static_cast<long>(surfaceNodes_.size());
  // Every step, on the solid's threads: each face's geometry, then each node's sums over its own
  // faces in increasing face order (nodeFaces_), the order in which a loop over the faces adds
  // them, so that the sums do not depend on the threads.
#if defined(_OPENMP)
#pragma omp parallel num_threads(threadsFor(faces_.size(), 4096))
#endif
  {
#if defined(_OPENMP)
#pragma omp for schedule(static)
#endif
    for (long f = 0; f < faceCount; ++f) {
      const Face &face = faces_[static_cast<std::size_t>(f)];
      const Vec2 a = at(positions, face[0]);
      const Vec2 b = at(positions, face[1]);
      const double length = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y));
      faceGeometry[static_cast<std::size_t>(f)] = FaceGeometry{a.x, a.y, b.x - a.x, b.y - a.y, length};
    }
#if defined(_OPENMP)
#pragma omp for schedule(static)
#endif
    for (long s = 0; s < slotCount; ++s) {
      const auto slot = static_cast<std::size_t>(s);
      const int node = surfaceNodes_[slot];
      double sum = 0.0;
      double shortest = std::numeric_limits<double>::infinity();
      for (int k = nodeFaceStart_[slot]; k < nodeFaceStart_[slot + 1]; ++k) {
        const int f = nodeFaces_[static_cast<std::size_t>(k)];
        const Face &face = faces_[static_cast<std::size_t>(f)];
        const double length = faceGeometry[static_cast<std::size_t>(f)].length;
        if (parameters_.axisymmetric) {
          // Ring area of the half face next to the node: 2 pi (L/2) (mean radius of that half).
          const double own = std::max(at(positions, node).x, 0.0);
          const double other = std::max(at(positions, face[0] == node ? face[1] : face[0]).x, 0.0);
          sum += std::numbers::pi * length * (3.0 * own + other) / 4.0;
        } else {
          sum += 0.5 * length;
        }
        shortest = std::min(shortest, length);
      }
      tributary[slot] = sum;
      shortestFace[slot] = shortest;
    }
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
