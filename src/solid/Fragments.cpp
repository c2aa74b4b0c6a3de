#include "blast/solid/Fragments.h"

#include <blast/core/Error.h>

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <string>
#include <tuple>

namespace blast::solid {

template <class Sets>
Fragments Fragments::number(Sets &sets, std::span<const std::array<int, 3>> triangles,
                            std::size_t nodeCount) {
  const std::size_t triangleCount = triangles.size();
  Fragments result;
  result.triangleFragment_.assign(triangleCount, -1);
  std::vector<int> idOfRoot(triangleCount, -1);
  for (std::size_t t = 0; t < triangleCount; ++t) {
    const std::size_t root = sets.find_set(t);
    if (idOfRoot[root] < 0) {
      idOfRoot[root] = static_cast<int>(result.count_++);
    }
    result.triangleFragment_[t] = idOfRoot[root];
  }
  result.nodeFragment_.assign(nodeCount, -1);
  for (std::size_t t = 0; t < triangleCount; ++t) {
    for (const int node : triangles[t]) {
      int &fragment = result.nodeFragment_[static_cast<std::size_t>(node)];
      if (fragment < 0) {
        fragment = result.triangleFragment_[t];
      }
    }
  }
  return result;
}

Fragments Fragments::compute(const MeshEdges &edges, std::span<const char> separated, std::size_t nodeCount) {
  if (separated.size() != edges.edgeTriangle.size()) {
    throw Error("fragments: need one separated flag per edge");
  }
  boost::disjoint_sets_with_storage<> sets(edges.triangles.size());
  for (std::size_t e = 0; e < separated.size(); ++e) {
    const auto &pair = edges.edgeTriangle[e];
    if (pair[1] >= 0 && separated[e] == 0) {
      sets.union_set(static_cast<std::size_t>(pair[0]), static_cast<std::size_t>(pair[1]));
    }
  }
  return number(sets, edges.triangles, nodeCount);
}

Fragments Fragments::compute(std::span<const std::array<int, 3>> triangles,
                             std::span<const std::array<int, 2>> brokenTrianglePairs, std::size_t nodeCount,
                             std::span<const std::array<int, 2>> joinedTrianglePairs) {
  const std::size_t triangleCount = triangles.size();
  for (const auto &triangle : triangles) {
    for (const int node : triangle) {
      if (node < 0 || static_cast<std::size_t>(node) >= nodeCount) {
        throw Error("fragments: triangle node id " + std::to_string(node) + " outside [0, " +
                    std::to_string(nodeCount) + ")");
      }
    }
  }
  auto checkPair = [triangleCount](const std::array<int, 2> &pair) {
    if (pair[0] < 0 || pair[1] < 0 || static_cast<std::size_t>(pair[0]) >= triangleCount ||
        static_cast<std::size_t>(pair[1]) >= triangleCount) {
      throw Error("fragments: a triangle pair names a triangle outside [0, " + std::to_string(triangleCount) +
                  ")");
    }
  };
  std::vector<std::pair<int, int>> broken;
  broken.reserve(brokenTrianglePairs.size());
  for (const auto &pair : brokenTrianglePairs) {
    checkPair(pair);
    broken.emplace_back(std::min(pair[0], pair[1]), std::max(pair[0], pair[1]));
  }
  for (const auto &pair : joinedTrianglePairs) {
    checkPair(pair);
  }
  std::sort(broken.begin(), broken.end());

  // Edges as (low node, high node, triangle); equal node pairs are shared edges.
  std::vector<std::tuple<int, int, int>> edges;
  edges.reserve(3 * triangleCount);
  for (std::size_t t = 0; t < triangleCount; ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = triangles[t][static_cast<std::size_t>(k)];
      const int b = triangles[t][static_cast<std::size_t>((k + 1) % 3)];
      edges.emplace_back(std::min(a, b), std::max(a, b), static_cast<int>(t));
    }
  }
  std::sort(edges.begin(), edges.end());

  boost::disjoint_sets_with_storage<> sets(triangleCount);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && std::get<0>(edges[j]) == std::get<0>(edges[i]) &&
           std::get<1>(edges[j]) == std::get<1>(edges[i])) {
      ++j;
    }
    // Normally two triangles per interior edge; a non-manifold edge joins all of its triangles.
    for (std::size_t p = i; p < j; ++p) {
      for (std::size_t q = p + 1; q < j; ++q) {
        const int t0 = std::get<2>(edges[p]);
        const int t1 = std::get<2>(edges[q]);
        if (t0 != t1 && !std::binary_search(broken.begin(), broken.end(),
                                            std::pair<int, int>{std::min(t0, t1), std::max(t0, t1)})) {
          sets.union_set(static_cast<std::size_t>(t0), static_cast<std::size_t>(t1));
        }
      }
    }
    i = j;
  }

  for (const auto &pair : joinedTrianglePairs) {
    sets.union_set(static_cast<std::size_t>(pair[0]), static_cast<std::size_t>(pair[1]));
  }

  return number(sets, triangles, nodeCount);
}

std::vector<FragmentMotion> Fragments::motion(std::span<const double> nodeMass,
                                              std::span<const double> positions,
                                              std::span<const double> velocities) const {
  const std::size_t nodeCount = nodeFragment_.size();
  if (nodeMass.size() < nodeCount || positions.size() < 2 * nodeCount || velocities.size() < 2 * nodeCount) {
    throw Error("fragments: need one mass and two position and velocity values for each of the " +
                std::to_string(nodeCount) + " nodes");
  }
  std::vector<FragmentMotion> result(count_);
  for (const int fragment : triangleFragment_) {
    ++result[static_cast<std::size_t>(fragment)].triangles;
  }
  std::vector<std::array<double, 2>> firstMoment(count_, {0.0, 0.0});
  for (std::size_t n = 0; n < nodeCount; ++n) {
    if (nodeFragment_[n] < 0) {
      continue;
    }
    const auto f = static_cast<std::size_t>(nodeFragment_[n]);
    const double m = nodeMass[n];
    FragmentMotion &fragment = result[f];
    fragment.mass += m;
    ++fragment.nodes;
    firstMoment[f][0] += m * positions[2 * n];
    firstMoment[f][1] += m * positions[2 * n + 1];
    fragment.momentum[0] += m * velocities[2 * n];
    fragment.momentum[1] += m * velocities[2 * n + 1];
  }
  for (std::size_t f = 0; f < count_; ++f) {
    FragmentMotion &fragment = result[f];
    if (fragment.mass > 0.0) {
      for (std::size_t k = 0; k < 2; ++k) {
        fragment.centre[k] = firstMoment[f][k] / fragment.mass;
        fragment.velocity[k] = fragment.momentum[k] / fragment.mass;
      }
    }
  }
  return result;
}

} // namespace blast::solid
