#include "blast/solid/CrackInitiation.h"

#include <algorithm>
#include <cmath>

namespace blast::solid {

CrackInitiation::CrackInitiation(const FractureSettings &settings)
    : tensileStrength_(settings.tensileStrength), shearStrength_(settings.shearStrength),
      principal_(settings.initiation == Initiation::PrincipalStress && settings.shearStrength <= 0.0),
      criterion_(settings.tensileStrength, settings.shearStrength) {}

std::vector<int> CrackInitiation::failingEdges(const MeshEdges &edges,
                                               std::span<const std::array<double, 3>> stress,
                                               std::span<const double> positions, int threads,
                                               std::vector<char> &flagged) const {
  const bool mixed = shearStrength_ > 0.0;
  const auto nt = static_cast<long>(edges.triangles.size());
  // An edge's averaged traction cannot exceed the larger principal stress of its two triangles,
  // nor its shear the larger maximum shear: triangles below both bounds cannot fail an edge.
  flagged.assign(edges.triangles.size(), 0);
  long count = 0;
#pragma omp parallel for reduction(+ : count) schedule(static) num_threads(threads) if (threads > 1 && nt > 4000)
  for (long t = 0; t < nt; ++t) {
    // A triangle whose inner edges have all failed has no edge left to fail (most of a shattered
    // block).
    bool intactEdge = false;
    for (const int e : edges.triangleEdge[t]) {
      intactEdge = intactEdge || (edges.edgeTriangle[e][1] >= 0 && edges.edgeInterface[e] < 0);
    }
    if (!intactEdge) {
      continue;
    }
    const auto &s = stress[t];
    const double mean = 0.5 * (s[0] + s[1]);
    const double half = 0.5 * (s[0] - s[1]);
    const double radius = std::sqrt(half * half + s[2] * s[2]); // (hypot's care for overflow costs 3x)
    const double tension = (mean + radius) / tensileStrength_;
    bool candidate = tension >= 1.0;
    if (mixed) {
      const double shear = radius / shearStrength_;
      candidate = std::max(tension, shear) >= std::sqrt(0.5);
    }
    if (candidate) {
      flagged[t] = 1;
      ++count;
    }
  }
  std::vector<int> failing;
  if (count == 0) {
    return failing;
  }
  const double *x = positions.data();
  // The edge each flagged triangle in [begin, end) fails, in triangle order (repeats possible).
  const auto scan = [&](long begin, long end, std::vector<int> &out) {
    for (long t = begin; t < end; ++t) {
      if (flagged[t] == 0) {
        continue;
      }
      int best = -1;
      double bestAlignment = -1.0;
      for (int k = 0; k < 3; ++k) {
        const int e = edges.triangleEdge[t][k];
        const auto &pair = edges.edgeTriangle[e];
        if (pair[1] < 0 || (!principal_ && edges.edgeInterface[e] >= 0)) {
          continue;
        }
        // Edge traction: evaluate each edge once, from its first flagged triangle.
        if (!principal_ && pair[0] != t && flagged[pair[0]] != 0) {
          continue;
        }
        const auto [a, b] = edges.nodes(pair[0], edges.edgeLocal[e][0]);
        double tx = x[2 * b] - x[2 * a], ty = x[2 * b + 1] - x[2 * a + 1];
        const double length = std::sqrt(tx * tx + ty * ty);
        tx /= length;
        ty /= length;
        const double nx = ty, ny = -tx;
        const auto &s0 = stress[pair[0]];
        const auto &s1 = stress[pair[1]];
        const double sxx = 0.5 * (s0[0] + s1[0]), syy = 0.5 * (s0[1] + s1[1]), sxy = 0.5 * (s0[2] + s1[2]);
        const double tractionX = sxx * nx + sxy * ny, tractionY = sxy * nx + syy * ny;
        const double normal = tractionX * nx + tractionY * ny;
        const double shear = tractionX * tx + tractionY * ty;
        if (!principal_) {
          if (criterion_.fails(normal, shear)) {
            out.push_back(e);
          }
          continue;
        }
        // Rankine on the principal stress of the averaged state (no shear term in this path).
        const double halfDifference = 0.5 * (sxx - syy);
        const double largest = 0.5 * (sxx + syy) + std::sqrt(halfDifference * halfDifference + sxy * sxy);
        // The best-aligned edge of the triangle, failed or not: when it has failed already, that
        // crack relieves sigma_1 and no second edge of the triangle is opened for it.
        if (criterion_.fails(largest, 0.0) && normal / largest > bestAlignment) {
          bestAlignment = normal / largest;
          best = e;
        }
      }
      if (best >= 0 && edges.edgeInterface[best] < 0) {
        out.push_back(best);
      }
    }
  };
  // Each thread scans a contiguous share; the shares are joined in order and each edge kept at its
  // first appearance: the list is the one a single scan gives.
  const int parts = std::max(1, threads);
  std::vector<std::vector<int>> found(static_cast<std::size_t>(parts));
#pragma omp parallel for schedule(static, 1) num_threads(parts) if (parts > 1)
  for (int part = 0; part < parts; ++part) {
    const long chunk = (nt + parts - 1) / parts;
    scan(std::min(nt, part * chunk), std::min(nt, (part + 1) * chunk), found[static_cast<std::size_t>(part)]);
  }
  std::vector<char> taken(edges.edgeTriangle.size(), 0);
  for (const auto &list : found) {
    for (const int e : list) {
      if (taken[static_cast<std::size_t>(e)] == 0) {
        taken[static_cast<std::size_t>(e)] = 1;
        failing.push_back(e);
      }
    }
  }
  return failing;
}

} // namespace blast::solid
