#include "blast/solid/CrackNetwork.h"

#include "UnionFind.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace blast::solid {

bool Crack::touches(int group) const {
  return std::find(boundaries.begin(), boundaries.end(), group) != boundaries.end();
}

double CrackNetwork::totalLength() const {
  double total = 0.0;
  for (const auto &crack : cracks) {
    total += crack.length;
  }
  return total;
}

CrackNetwork crackTopology(std::span<const int> failedEdges, const MeshEdges &edges,
                           std::span<const int> meshNode, std::span<const std::vector<int>> meshNodeGroups,
                           std::span<const int> origins) {
  // Runs after every crack insertion of a coupled run, on a cache the solid's step has just
  // flushed: each face's mesh nodes and each mesh node's groups are read once, into flat arrays,
  // and every later pass works on those.
  CrackNetwork network;
  const std::size_t count = failedEdges.size();
  const std::size_t meshNodes = meshNodeGroups.size();
  std::vector<std::array<int, 2>> meshOf(count); // the mesh nodes of each face's first side
  std::vector<int> firstAtMeshNode(meshNodes + 1, 0);
  network.faces.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const int edge = failedEdges[i];
    const auto &tri = edges.edgeTriangle[edge];
    CrackFace &out = network.faces[i];
    out.edge = static_cast<int>(i);
    out.sideA = edges.nodes(tri[0], edges.edgeLocal[edge][0]);
    const auto b = edges.nodes(tri[1], edges.edgeLocal[edge][1]);
    out.sideB = {b[1], b[0]};
    for (std::size_t k = 0; k < 2; ++k) {
      meshOf[i][k] = meshNode[static_cast<std::size_t>(out.sideA[k])];
      ++firstAtMeshNode[static_cast<std::size_t>(meshOf[i][k]) + 1];
    }
  }
  std::partial_sum(firstAtMeshNode.begin(), firstAtMeshNode.end(), firstAtMeshNode.begin());
  std::vector<int> facesAtMeshNode(static_cast<std::size_t>(firstAtMeshNode.back()));
  {
    std::vector<int> filled(firstAtMeshNode.begin(), firstAtMeshNode.end() - 1);
    for (std::size_t i = 0; i < count; ++i) {
      for (const int m : meshOf[i]) {
        facesAtMeshNode[static_cast<std::size_t>(filled[static_cast<std::size_t>(m)]++)] =
            static_cast<int>(i);
      }
    }
  }
  const auto facesAtMesh = [&](int m) {
    const auto at = static_cast<std::size_t>(m);
    return std::span<const int>(facesAtMeshNode)
        .subspan(static_cast<std::size_t>(firstAtMeshNode[at]),
                 static_cast<std::size_t>(firstAtMeshNode[at + 1] - firstAtMeshNode[at]));
  };
  // The boundary groups of the mesh nodes that faces touch, flat (most touch none).
  std::vector<int> firstGroup(meshNodes + 1, 0);
  std::vector<int> groupsFlat;
  for (std::size_t m = 0; m < meshNodes; ++m) {
    if (firstAtMeshNode[m + 1] > firstAtMeshNode[m]) {
      groupsFlat.insert(groupsFlat.end(), meshNodeGroups[m].begin(), meshNodeGroups[m].end());
    }
    firstGroup[m + 1] = static_cast<int>(groupsFlat.size());
  }
  const auto groupsAt = [&](int m) {
    const auto at = static_cast<std::size_t>(m);
    return std::span<const int>(groupsFlat)
        .subspan(static_cast<std::size_t>(firstGroup[at]),
                 static_cast<std::size_t>(firstGroup[at + 1] - firstGroup[at]));
  };

  std::vector<int> parent(count);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t m = 0; m < meshNodes; ++m) {
    const auto list = facesAtMesh(static_cast<int>(m));
    for (std::size_t k = 1; k < list.size(); ++k) {
      detail::unite(parent, list[0], list[k]);
    }
  }
  // Cracks in the order of their first face (the root: the smallest index of its component).
  std::vector<int> crackOf(count, -1);
  std::vector<int> sizes;
  for (std::size_t i = 0; i < count; ++i) {
    const auto root = static_cast<std::size_t>(detail::findRoot(parent, static_cast<int>(i)));
    if (root == i) {
      crackOf[i] = static_cast<int>(sizes.size());
      sizes.push_back(0);
    } else {
      crackOf[i] = crackOf[root];
    }
    ++sizes[static_cast<std::size_t>(crackOf[i])];
  }
  network.cracks.resize(sizes.size());
  for (std::size_t c = 0; c < sizes.size(); ++c) {
    network.cracks[c].faces.reserve(static_cast<std::size_t>(sizes[c]));
  }
  for (std::size_t i = 0; i < count; ++i) {
    auto &crack = network.cracks[static_cast<std::size_t>(crackOf[i])];
    crack.faces.push_back(static_cast<int>(i));
    for (const int m : meshOf[i]) {
      for (const int g : groupsAt(m)) {
        if (!crack.touches(g)) {
          crack.boundaries.push_back(g);
        }
      }
    }
  }
  std::vector<int> distance(count, -1);
  for (auto &crack : network.cracks) {
    if (crack.boundaries.empty()) {
      crack.orderedFaces = crack.faces;
      continue;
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
      for (const int m : meshOf[static_cast<std::size_t>(i)]) {
        const auto groups = groupsAt(m);
        if (distance[static_cast<std::size_t>(i)] < 0 &&
            std::find(groups.begin(), groups.end(), group) != groups.end()) {
          distance[static_cast<std::size_t>(i)] = 0;
          frontier.push_back(i);
        }
      }
    }
    for (std::size_t head = 0; head < frontier.size(); ++head) {
      const auto i = static_cast<std::size_t>(frontier[head]);
      for (const int m : meshOf[i]) {
        for (const int j : facesAtMesh(m)) {
          if (distance[static_cast<std::size_t>(j)] < 0) {
            distance[static_cast<std::size_t>(j)] = distance[i] + 1;
            frontier.push_back(j);
          }
        }
      }
    }
  }
  return network;
}

void measureCracks(CrackNetwork &network, std::span<const double> positions,
                   std::span<const CrackFaceState> state) {
  const double *x = positions.data();
  for (std::size_t i = 0; i < network.faces.size(); ++i) {
    CrackFace &out = network.faces[i];
    double tx = (x[2 * out.sideA[1]] - x[2 * out.sideA[0]]) + (x[2 * out.sideB[1]] - x[2 * out.sideB[0]]);
    double ty = (x[2 * out.sideA[1] + 1] - x[2 * out.sideA[0] + 1]) +
                (x[2 * out.sideB[1] + 1] - x[2 * out.sideB[0] + 1]);
    const double twice = std::hypot(tx, ty);
    out.length = 0.5 * twice;
    tx /= twice;
    ty /= twice;
    out.opening = {};
    out.sliding = {};
    for (int k = 0; k < 2 && !state[i].shut; ++k) {
      const int p = out.sideA[k], q = out.sideB[k];
      const double gx = x[2 * q] - x[2 * p], gy = x[2 * q + 1] - x[2 * p + 1];
      out.opening[k] = gx * ty - gy * tx;
      out.sliding[k] = gx * tx + gy * ty;
    }
    out.separated = state[i].separated;
    out.damage = state[i].damage;
  }
  for (auto &crack : network.cracks) {
    crack.length = 0.0;
    crack.area = 0.0;
    crack.meanOpening = 0.0;
    for (int i : crack.faces) {
      const auto &f = network.faces[static_cast<std::size_t>(i)];
      crack.length += f.length;
      crack.area += f.length * 0.5 * (std::max(f.opening[0], 0.0) + std::max(f.opening[1], 0.0));
      crack.meanOpening += f.length * 0.5 * (f.opening[0] + f.opening[1]);
    }
    crack.meanOpening = crack.length > 0.0 ? crack.meanOpening / crack.length : 0.0;
  }
}

} // namespace blast::solid
