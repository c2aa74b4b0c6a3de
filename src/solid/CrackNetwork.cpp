#include "blast/solid/CrackNetwork.h"

#include "UnionFind.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>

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
  CrackNetwork network;
  const std::size_t count = failedEdges.size();
  std::vector<int> parent(count);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<std::vector<int>> facesAtMeshNode(meshNodeGroups.size());
  for (std::size_t i = 0; i < count; ++i) {
    const int edge = failedEdges[i];
    const auto &tri = edges.edgeTriangle[edge];
    CrackFace out;
    out.edge = static_cast<int>(i);
    out.sideA = edges.nodes(tri[0], edges.edgeLocal[edge][0]);
    const auto b = edges.nodes(tri[1], edges.edgeLocal[edge][1]);
    out.sideB = {b[1], b[0]};
    network.faces.push_back(out);
    for (int node : out.sideA) {
      facesAtMeshNode[meshNode[node]].push_back(static_cast<int>(i));
    }
  }
  for (const auto &list : facesAtMeshNode) {
    for (std::size_t k = 1; k < list.size(); ++k) {
      detail::unite(parent, list[0], list[k]);
    }
  }
  std::vector<int> crackOf(count, -1);
  for (std::size_t i = 0; i < count; ++i) {
    const int root = detail::findRoot(parent, static_cast<int>(i));
    if (crackOf[root] < 0) {
      crackOf[root] = static_cast<int>(network.cracks.size());
      network.cracks.emplace_back();
    }
    crackOf[i] = crackOf[root];
    auto &crack = network.cracks[crackOf[i]];
    crack.faces.push_back(static_cast<int>(i));
    for (int node : network.faces[i].sideA) {
      for (int g : meshNodeGroups[meshNode[node]]) {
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
    // Breadth-first from the faces on its origin, over shared mesh nodes.
    int group = crack.boundaries.front();
    for (const int origin : origins) {
      if (crack.touches(origin)) {
        group = origin;
        break;
      }
    }
    std::queue<int> frontier;
    for (int i : crack.faces) {
      for (int node : network.faces[i].sideA) {
        const auto &groups = meshNodeGroups[meshNode[node]];
        if (distance[i] < 0 && std::find(groups.begin(), groups.end(), group) != groups.end()) {
          distance[i] = 0;
          frontier.push(i);
        }
      }
    }
    while (!frontier.empty()) {
      const int i = frontier.front();
      frontier.pop();
      crack.orderedFaces.push_back(i);
      for (int node : network.faces[i].sideA) {
        for (int j : facesAtMeshNode[meshNode[node]]) {
          if (distance[j] < 0) {
            distance[j] = distance[i] + 1;
            frontier.push(j);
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
