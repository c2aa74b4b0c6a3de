#include "blast/solid/CrackTopology.h"

#include "UnionFind.h"

#include <algorithm>
#include <numeric>

namespace blast::solid {

void CrackTopology::reset() {
  network_ = {};
  meshOf_.clear();
  facesAtMesh_.clear();
  parent_.clear();
  distance_.clear();
}

void CrackTopology::addFaces(std::span<const int> failedEdges, std::span<const int> meshNode) {
  const std::size_t known = meshOf_.size();
  const std::size_t count = failedEdges.size();
  meshOf_.resize(count);
  parent_.resize(count);
  distance_.resize(count, -1);
  std::iota(parent_.begin() + static_cast<std::ptrdiff_t>(known), parent_.end(), static_cast<int>(known));
  for (std::size_t i = known; i < count; ++i) {
    for (std::size_t k = 0; k < 2; ++k) {
      const int m = meshNode[static_cast<std::size_t>(network_.faces[i].sideA[k])];
      meshOf_[i][k] = m;
      // Faces that share a mesh node are one crack; each node's list stays in increasing order.
      auto &list = facesAtMesh_[static_cast<std::size_t>(m)];
      if (!list.empty()) {
        detail::unite(parent_, list.front(), static_cast<int>(i));
      }
      list.push_back(static_cast<int>(i));
    }
  }
}

const CrackNetwork &CrackTopology::extend(std::span<const int> failedEdges, const MeshEdges &edges,
                                          std::span<const int> meshNode,
                                          std::span<const std::vector<int>> meshNodeGroups,
                                          std::span<const int> origins) {
  if (failedEdges.size() < network_.faces.size() || facesAtMesh_.size() != meshNodeGroups.size()) {
    reset();
    facesAtMesh_.resize(meshNodeGroups.size());
  }
  const std::size_t known = network_.faces.size();
  const std::size_t count = failedEdges.size();
  network_.faces.resize(count);
  // Every face's sides: a node split renumbers the corners of the triangles beside it.
  for (std::size_t i = 0; i < count; ++i) {
    const int edge = failedEdges[i];
    const auto &tri = edges.edgeTriangle[edge];
    CrackFace &out = network_.faces[i];
    out.edge = static_cast<int>(i);
    out.sideA = edges.nodes(tri[0], edges.edgeLocal[edge][0]);
    const auto b = edges.nodes(tri[1], edges.edgeLocal[edge][1]);
    out.sideB = {b[1], b[0]};
  }
  if (count == known) {
    return network_;
  }
  try {
    extendCracks(failedEdges, meshNode, meshNodeGroups, origins);
  } catch (...) {
    reset(); // half extended (an allocation failed): the next call builds all anew
    throw;
  }
  return network_;
}

void CrackTopology::extendCracks(std::span<const int> failedEdges, std::span<const int> meshNode,
                                 std::span<const std::vector<int>> meshNodeGroups,
                                 std::span<const int> origins) {
  const std::size_t known = meshOf_.size();
  const std::size_t count = failedEdges.size();
  addFaces(failedEdges, meshNode);

  // The cracks new faces reached, rebuilt; the others kept. Cracks stay in the order of their
  // first face (the root), and a new face's index exceeds every earlier one: a merged crack takes
  // the place of the first it absorbed, and new cracks follow the old ones.
  std::vector<char> reached(count, 0);
  for (std::size_t i = known; i < count; ++i) {
    reached[static_cast<std::size_t>(detail::findRoot(parent_, static_cast<int>(i)))] = 1;
  }
  std::vector<int> rebuiltAt(count, -1); // root -> its crack in `cracks`
  std::vector<Crack> cracks;
  cracks.reserve(network_.cracks.size() + (count - known));
  for (auto &crack : network_.cracks) {
    const auto root = static_cast<std::size_t>(detail::findRoot(parent_, crack.faces.front()));
    if (reached[root] == 0) {
      cracks.push_back(std::move(crack));
    } else if (rebuiltAt[root] < 0) {
      rebuiltAt[root] = static_cast<int>(cracks.size());
      cracks.push_back(std::move(crack));
    } else {
      auto &into = cracks[static_cast<std::size_t>(rebuiltAt[root])].faces;
      into.insert(into.end(), crack.faces.begin(), crack.faces.end());
    }
  }
  for (std::size_t i = known; i < count; ++i) {
    const auto root = static_cast<std::size_t>(detail::findRoot(parent_, static_cast<int>(i)));
    if (rebuiltAt[root] < 0) {
      rebuiltAt[root] = static_cast<int>(cracks.size());
      cracks.emplace_back();
    }
    cracks[static_cast<std::size_t>(rebuiltAt[root])].faces.push_back(static_cast<int>(i));
  }
  network_.cracks = std::move(cracks);
  for (std::size_t root = 0; root < count; ++root) {
    if (rebuiltAt[root] >= 0) {
      orderCrack(network_.cracks[static_cast<std::size_t>(rebuiltAt[root])], meshNodeGroups, origins);
    }
  }
}

void CrackTopology::orderCrack(Crack &crack, std::span<const std::vector<int>> meshNodeGroups,
                               std::span<const int> origins) {
  std::sort(crack.faces.begin(), crack.faces.end()); // merged cracks' faces were appended
  crack.boundaries.clear();
  for (const int i : crack.faces) {
    distance_[static_cast<std::size_t>(i)] = -1;
    for (const int m : meshOf_[static_cast<std::size_t>(i)]) {
      for (const int g : meshNodeGroups[static_cast<std::size_t>(m)]) {
        if (!crack.touches(g)) {
          crack.boundaries.push_back(g);
        }
      }
    }
  }
  crack.orderedFaces.clear();
  if (crack.boundaries.empty()) {
    crack.orderedFaces = crack.faces;
    return;
  }
  // Breadth-first from the faces on its origin, over shared mesh nodes: the order is the queue.
  int group = crack.boundaries.front();
  for (const int origin : origins) {
    if (crack.touches(origin)) {
      group = origin;
      break;
    }
  }
  auto &frontier = crack.orderedFaces;
  frontier.reserve(crack.faces.size());
  for (const int i : crack.faces) {
    for (const int m : meshOf_[static_cast<std::size_t>(i)]) {
      const auto &groups = meshNodeGroups[static_cast<std::size_t>(m)];
      if (distance_[static_cast<std::size_t>(i)] < 0 &&
          std::find(groups.begin(), groups.end(), group) != groups.end()) {
        distance_[static_cast<std::size_t>(i)] = 0;
        frontier.push_back(i);
      }
    }
  }
  for (std::size_t head = 0; head < frontier.size(); ++head) {
    const auto i = static_cast<std::size_t>(frontier[head]);
    for (const int m : meshOf_[i]) {
      for (const int j : facesAtMesh_[static_cast<std::size_t>(m)]) {
        if (distance_[static_cast<std::size_t>(j)] < 0) {
          distance_[static_cast<std::size_t>(j)] = distance_[i] + 1;
          frontier.push_back(j);
        }
      }
    }
  }
}

CrackNetwork crackTopology(std::span<const int> failedEdges, const MeshEdges &edges,
                           std::span<const int> meshNode, std::span<const std::vector<int>> meshNodeGroups,
                           std::span<const int> origins) {
  CrackTopology topology;
  topology.extend(failedEdges, edges, meshNode, meshNodeGroups, origins);
  return std::move(topology.network());
}

} // namespace blast::solid
