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
  CrackNetwork network;
  const std::size_t count = failedEdges.size();
  std::vector<int> parent(count);
  std::iota(parent.begin(), parent.end(), 0);
  // The faces at each mesh node (their first side's nodes), as one array in face order.
  std::vector<int> firstAtMeshNode(meshNodeGroups.size() + 1, 0);
  network.faces.reserve(count);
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
      ++firstAtMeshNode[static_cast<std::size_t>(meshNode[node]) + 1];
    }
  }
  std::partial_sum(firstAtMeshNode.begin(), firstAtMeshNode.end(), firstAtMeshNode.begin());
  std::vector<int> facesAtMeshNode(static_cast<std::size_t>(firstAtMeshNode.back()));
  {
    std::vector<int> filled(firstAtMeshNode.begin(), firstAtMeshNode.end() - 1);
    for (std::size_t i = 0; i < count; ++i) {
      for (int node : network.faces[i].sideA) {
        facesAtMeshNode[static_cast<std::size_t>(filled[static_cast<std::size_t>(meshNode[node])]++)] =
            static_cast<int>(i);
      }
    }
  }
  const auto facesAtMesh = [&](std::size_t m) {
    return std::span<const int>(facesAtMeshNode)
        .subspan(static_cast<std::size_t>(firstAtMeshNode[m]),
                 static_cast<std::size_t>(firstAtMeshNode[m + 1] - firstAtMeshNode[m]));
  };
  for (std::size_t m = 0; m < meshNodeGroups.size(); ++m) {
    const auto list = facesAtMesh(m);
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
  std::vector<int> frontier; // breadth-first: faces in the order they are reached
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
    frontier.clear();
    for (int i : crack.faces) {
      for (int node : network.faces[i].sideA) {
        const auto &groups = meshNodeGroups[meshNode[node]];
        if (distance[i] < 0 && std::find(groups.begin(), groups.end(), group) != groups.end()) {
          distance[i] = 0;
          frontier.push_back(i);
        }
      }
    }
    for (std::size_t head = 0; head < frontier.size(); ++head) {
      const int i = frontier[head];
      crack.orderedFaces.push_back(i);
      for (int node : network.faces[i].sideA) {
        for (int j : facesAtMesh(static_cast<std::size_t>(meshNode[node]))) {
          if (distance[j] < 0) {
            distance[j] = distance[i] + 1;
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
