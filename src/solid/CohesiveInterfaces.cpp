#include "blast/solid/CohesiveInterfaces.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

namespace blast::solid {

CohesiveInterfaces::CohesiveInterfaces(const FractureSettings &fracture) : fracture_(fracture) {
  if (fracture.enabled) {
    law_.emplace(fracture.tensileStrength, fracture.fractureEnergy, fracture.softening);
  }
}

int CohesiveInterfaces::insert(const MeshEdges &edges, int edge, double length0, double shearModulus,
                               std::array<double, 2> weight) {
  assert(law_);
  CohesiveInterface face;
  face.edge = edge;
  // Penalty factor x E / L, with E ~ 2.5 mu: stiff against the elements, a small initial branch.
  face.penalty = fracture_.penaltyFactor * 2.5 * shearModulus / length0;
  face.initialOpening = fracture_.tensileStrength / face.penalty;
  face.length0 = length0;
  face.weight = weight;
  face.maxOpening = {face.initialOpening, face.initialOpening};
  append(face, edges);
  // The preloaded initial branch stores f_t d0 / 2 per area at insertion: booked as work done
  // on the solid so that the balance stays closed (it is ~1e-4 of G_f).
  insertionEnergy_ += cached_.back().preload * (face.weight[0] + face.weight[1]);
  return static_cast<int>(faces_.size()) - 1;
}

int CohesiveInterfaces::addJoint(const MeshEdges &edges, int edge, double length0, double shearModulus,
                                 std::array<double, 2> weight) {
  CohesiveInterface face;
  face.edge = edge;
  face.length0 = length0;
  // No cohesion and no initial branch: the faces push back only where they overlap.
  face.penalty = fracture_.penaltyFactor * 2.5 * shearModulus / length0;
  face.initialOpening = 0.0;
  face.weight = weight;
  face.separated = true;
  append(face, edges);
  return static_cast<int>(faces_.size()) - 1;
}

void CohesiveInterfaces::append(const CohesiveInterface &face, const MeshEdges &edges) {
  faces_.push_back(face);
  cached_.emplace_back();
  ends_.emplace_back();
  edges_.push_back(face.edge);
  springBound_.push_back(springBoundOf(face));
  handedOver_.push_back(0);
  link(faces_.size() - 1, edges);
  cacheLaw(faces_.size() - 1);
}

std::array<double, 2> CohesiveInterfaces::springBoundOf(const CohesiveInterface &face) {
  return {2.0 * face.penalty * face.weight[0], 2.0 * face.penalty * face.weight[1]};
}

void CohesiveInterfaces::link(std::size_t i, const MeshEdges &edges) {
  const int edge = faces_[i].edge;
  const auto &tri = edges.edgeTriangle[edge];
  const auto sideA = edges.nodes(tri[0], edges.edgeLocal[edge][0]);
  const auto sideB = edges.nodes(tri[1], edges.edgeLocal[edge][1]);
  // The two sides run in opposite directions: side A's first node faces side B's second.
  ends_[i] = {{{sideA[0], sideB[1]}, {sideA[1], sideB[0]}}};
}

void CohesiveInterfaces::cacheLaw(std::size_t i) {
  const auto &face = faces_[i];
  auto &cached = cached_[i];
  if (!law_ || !(face.initialOpening > 0.0)) {
    cached = {}; // a joint: no initial branch, no cohesion
    return;
  }
  cached.initial = law_->initialBranch(face.initialOpening);
  cached.preload = law_->respond(face.initialOpening, face.initialOpening, cached.initial).storedEnergy;
  for (int k = 0; k < 2; ++k) {
    cached.stiffness[k] = law_->respond(0.0, face.maxOpening[k], cached.initial).stiffness;
  }
}

void CohesiveInterfaces::relink(const MeshEdges &edges, std::span<const int> triangles) {
  for (const int t : triangles) {
    for (const int e : edges.triangleEdge[t]) {
      if (edges.edgeInterface[e] >= 0) {
        link(static_cast<std::size_t>(edges.edgeInterface[e]), edges);
      }
    }
  }
}

void CohesiveInterfaces::relinkAll(const MeshEdges &edges) {
  for (std::size_t i = 0; i < faces_.size(); ++i) {
    link(i, edges);
  }
}

CohesiveInterfaces::Changes CohesiveInterfaces::addForces(std::span<const double> x,
                                                          std::span<double> force) {
  return addForces(x, force, 0, 1);
}

CohesiveInterfaces::Changes CohesiveInterfaces::addForces(std::span<const double> x, std::span<double> force,
                                                          std::size_t part, std::size_t parts) {
  Changes changes;
  const double beta2 = 1.0; // shear opening weight of the effective opening (Camacho & Ortiz)
  const double critical = law_ ? law_->criticalOpening() : 0.0;
  const double handOverGap = 0.1; // of the face length
  constexpr std::size_t block = 256;
  constexpr std::size_t prefetchAhead = 16;
  for (std::size_t first = part * block; first < faces_.size(); first += parts * block) {
    const std::size_t last = std::min(faces_.size(), first + block);
    for (std::size_t i = first; i < last; ++i) {
      if (i + prefetchAhead < last && handedOver_[i + prefetchAhead] == 0) {
        // The end nodes of a face are scattered over the node arrays (copies are appended as edges
        // fail): fetch a later face's positions and forces while this one computes.
        for (const auto &end : ends_[i + prefetchAhead]) {
          __builtin_prefetch(&x[2 * static_cast<std::size_t>(end[0])]);
          __builtin_prefetch(&x[2 * static_cast<std::size_t>(end[1])]);
          __builtin_prefetch(&force[2 * static_cast<std::size_t>(end[0])], 1);
          __builtin_prefetch(&force[2 * static_cast<std::size_t>(end[1])], 1);
        }
      }
      if (handedOver_[i] != 0) {
        continue;
      }
      auto &face = faces_[i];
      auto &cached = cached_[i];
      const auto &ends = ends_[i];
      // A zipped end (node not yet duplicated) holds the insertion preload and no force.
      if (ends[0][0] == ends[0][1] && ends[1][0] == ends[1][1]) {
        face.stored = {face.weight[0] * cached.preload, face.weight[1] * cached.preload};
        continue;
      }
      // Mid-plane tangent of the two faces; normal out of side A (A runs p0 -> p1, B q1 -> q0).
      const int a0 = ends[0][0], a1 = ends[1][0], b0 = ends[1][1], b1 = ends[0][1];
      double tx = (x[2 * a1] - x[2 * a0]) + (x[2 * b0] - x[2 * b1]);
      double ty = (x[2 * a1 + 1] - x[2 * a0 + 1]) + (x[2 * b0 + 1] - x[2 * b1 + 1]);
      const double length = std::sqrt(tx * tx + ty * ty); // (no overflow at these scales: hypot costs 3x)
      tx /= length;
      ty /= length;
      const double nx = ty, ny = -tx;
      bool apart = true;
      for (int k = 0; k < 2; ++k) {
        const int p = ends[k][0], q = ends[k][1];
        if (p == q) {
          face.stored[k] = face.weight[k] * cached.preload;
          apart = false;
          continue;
        }
        const double gx = x[2 * q] - x[2 * p], gy = x[2 * q + 1] - x[2 * p + 1];
        // The normal opening is counted from -initialOpening, so that the new interface carries
        // f_t at zero gap: insertion does not release the edge's traction as a shock.
        const double dn = gx * nx + gy * ny + face.initialOpening, ds = gx * tx + gy * ty;
        double fx = 0.0, fy = 0.0, stored = 0.0;
        if (face.separated) {
          // No cohesion left: only the pair's own penalty keeps the faces apart until they are far
          // enough apart to hand over to general contact (opposite faces of a fresh crack nearly
          // coincide, where node-to-face search is ill-posed at kinks).
          fx = dn < 0.0 ? face.penalty * dn * nx : 0.0;
          fy = dn < 0.0 ? face.penalty * dn * ny : 0.0;
          stored = dn < 0.0 ? 0.5 * face.penalty * dn * dn : 0.0;
          const double gap = handOverGap * face.length0;
          apart = apart && gx * gx + gy * gy > gap * gap;
        } else {
          const double dnPositive = std::max(dn, 0.0);
          const double effective = std::sqrt(dnPositive * dnPositive + beta2 * ds * ds);
          if (effective > face.maxOpening[k]) {
            // The envelope moves on only while the opening grows; below it the secant holds.
            face.maxOpening[k] = effective;
            assert(law_); // only joints exist without fracture, and they are separated
            const auto response = law_->respond(effective, face.maxOpening[k], cached.initial);
            cached.stiffness[k] = response.stiffness;
            face.dissipated[k] = face.weight[k] * response.dissipatedEnergy;
          }
          const double stiffness = cached.stiffness[k];
          const double d = std::clamp(effective, 0.0, std::max(face.maxOpening[k], face.initialOpening));
          fx = stiffness * (dnPositive * nx + beta2 * ds * tx);
          fy = stiffness * (dnPositive * ny + beta2 * ds * ty);
          stored = 0.5 * stiffness * d * d;
          if (dn < 0.0) {
            // Zipped faces do not interpenetrate while cohesive (contact takes over once separated).
            fx += face.penalty * dn * nx;
            fy += face.penalty * dn * ny;
            stored += 0.5 * face.penalty * dn * dn;
          }
        }
        const double w = face.weight[k];
        force[2 * p] += w * fx;
        force[2 * p + 1] += w * fy;
        force[2 * q] -= w * fx;
        force[2 * q + 1] -= w * fy;
        face.stored[k] = w * stored;
      }
      if (!face.separated && face.maxOpening[0] >= critical && face.maxOpening[1] >= critical) {
        face.separated = true;
        changes.separated = true;
      } else if (face.separated && apart) {
        face.handedOver = true;
        handedOver_[i] = 1;
        face.stored = {0.0, 0.0};
        changes.handedOver = true;
      }
    }
  }
  return changes;
}

void CohesiveInterfaces::addSpringStiffness(std::span<double> rowBound) const {
  // Called at every change of the step (every step while a block breaks up): it reads only the
  // compact arrays, not the faces' state.
  for (std::size_t i = 0; i < faces_.size(); ++i) {
    if (handedOver_[i] != 0) {
      continue; // separated faces keep their pair penalty until handed over to contact
    }
    for (std::size_t k = 0; k < 2; ++k) {
      const auto [p, q] = ends_[i][k];
      if (p == q) {
        continue;
      }
      rowBound[static_cast<std::size_t>(p)] += springBound_[i][k];
      rowBound[static_cast<std::size_t>(q)] += springBound_[i][k];
    }
  }
}

void CohesiveInterfaces::handOver(std::size_t i) {
  faces_[i].handedOver = true;
  handedOver_[i] = 1;
  faces_[i].stored = {0.0, 0.0};
}

double CohesiveInterfaces::criticalOpening() const {
  // Without fracture every interface is a joint, separated from the start.
  return law_ ? law_->criticalOpening() : std::numeric_limits<double>::infinity();
}

double CohesiveInterfaces::damage(const CohesiveInterface &face) const {
  return face.separated ? 1.0
                        : std::min(1.0, std::max(face.maxOpening[0], face.maxOpening[1]) / criticalOpening());
}

void CohesiveInterfaces::restore(std::vector<CohesiveInterface> faces, double insertionEnergy) {
  faces_ = std::move(faces);
  insertionEnergy_ = insertionEnergy;
  cached_.assign(faces_.size(), Cached{});
  ends_.assign(faces_.size(), {});
  edges_.resize(faces_.size());
  springBound_.resize(faces_.size());
  handedOver_.resize(faces_.size());
  for (std::size_t i = 0; i < faces_.size(); ++i) {
    cacheLaw(i);
    springBound_[i] = springBoundOf(faces_[i]);
    edges_[i] = faces_[i].edge;
    handedOver_[i] = faces_[i].handedOver ? 1 : 0;
  }
}

} // namespace blast::solid
