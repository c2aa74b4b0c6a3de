#include "blast/solid/Topology.h"

#include "UnionFind.h"
#include "blast/core/Error.h"

#include <algorithm>
#include <numeric>
#include <utility>

namespace blast::solid {

Topology Topology::build(const Mesh &mesh) {
  Topology topo;
  topo.triangles = mesh.triangles;
  topo.meshNode.resize(mesh.nodeCount());
  std::iota(topo.meshNode.begin(), topo.meshNode.end(), 0);
  const std::size_t nt = topo.triangles.size();
  std::vector<std::pair<std::pair<int, int>, std::pair<int, int>>> half; // (min,max) -> (tri, local)
  half.reserve(3 * nt);
  for (std::size_t t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = topo.triangles[t][k], b = topo.triangles[t][(k + 1) % 3];
      half.push_back({{std::min(a, b), std::max(a, b)}, {static_cast<int>(t), k}});
    }
  }
  std::sort(half.begin(), half.end());
  topo.triangleEdge.assign(nt, {-1, -1, -1});
  topo.edgeTriangle.clear();
  topo.edgeLocal.clear();
  for (std::size_t i = 0; i < half.size();) {
    std::size_t j = i + 1;
    while (j < half.size() && half[j].first == half[i].first) {
      ++j;
    }
    if (j - i > 2) {
      throw Error("solid: an edge of the mesh is shared by more than two triangles");
    }
    const int e = static_cast<int>(topo.edgeTriangle.size());
    topo.edgeTriangle.push_back({half[i].second.first, j - i == 2 ? half[i + 1].second.first : -1});
    topo.edgeLocal.push_back({half[i].second.second, j - i == 2 ? half[i + 1].second.second : -1});
    for (std::size_t h = i; h < j; ++h) {
      topo.triangleEdge[half[h].second.first][half[h].second.second] = e;
    }
    i = j;
  }
  topo.edgeInterface.assign(topo.edgeTriangle.size(), -1);
  topo.nodeTriangles.assign(mesh.nodeCount(), {});
  for (std::size_t t = 0; t < nt; ++t) {
    for (int n : topo.triangles[t]) {
      topo.nodeTriangles[n].push_back(static_cast<int>(t));
    }
  }
  // Boundary groups: each mesh face is found as the directed edge of its triangle.
  topo.groupFaces.assign(mesh.groupNames.size(), {});
  topo.boundaryEdgeGroup.assign(topo.edgeTriangle.size(), -1);
  topo.meshNodeGroups.assign(mesh.nodeCount(), {});
  for (const auto &face : mesh.boundaryFaces) {
    const int a = face.nodes[0], b = face.nodes[1];
    bool found = false;
    for (int t : topo.nodeTriangles[a]) {
      for (int k = 0; k < 3 && !found; ++k) {
        if (topo.triangles[t][k] == a && topo.triangles[t][(k + 1) % 3] == b) {
          topo.groupFaces[face.group].push_back({t, k});
          topo.boundaryEdgeGroup[topo.triangleEdge[t][k]] = face.group;
          found = true;
        }
      }
    }
    for (int node : face.nodes) {
      auto &groups = topo.meshNodeGroups[node];
      if (std::find(groups.begin(), groups.end(), face.group) == groups.end()) {
        groups.push_back(face.group);
      }
    }
  }
  return topo;
}

std::vector<std::vector<int>> Topology::fanGroups(int node) const {
  const std::vector<int> fan = nodeTriangles[node];
  if (fan.size() <= 1) {
    return {fan};
  }
  std::vector<int> parent(fan.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t f = 0; f < fan.size(); ++f) {
    const int t = fan[f];
    const int local =
        static_cast<int>(std::find(triangles[t].begin(), triangles[t].end(), node) - triangles[t].begin());
    for (int side : {local, (local + 2) % 3}) { // the two edges of t at the node
      const int e = triangleEdge[t][side];
      if (edgeTriangle[e][1] < 0 || edgeInterface[e] >= 0) {
        continue;
      }
      const int other = edgeTriangle[e][0] == t ? edgeTriangle[e][1] : edgeTriangle[e][0];
      const auto it = std::find(fan.begin(), fan.end(), other);
      if (it != fan.end()) {
        detail::unite(parent, static_cast<int>(f), static_cast<int>(it - fan.begin()));
      }
    }
  }
  std::vector<std::vector<int>> groups;
  std::vector<int> groupOfRoot(fan.size(), -1);
  for (std::size_t f = 0; f < fan.size(); ++f) {
    const int root = detail::findRoot(parent, static_cast<int>(f));
    if (groupOfRoot[root] < 0) {
      groupOfRoot[root] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[groupOfRoot[root]].push_back(fan[f]);
  }
  return groups;
}

void Topology::moveToCopy(int node, int copy, const std::vector<int> &keep, const std::vector<int> &group) {
  nodeTriangles[node] = keep;
  meshNode.push_back(meshNode[node]);
  for (int t : group) {
    for (auto &n : triangles[t]) {
      if (n == node) {
        n = copy;
      }
    }
  }
  nodeTriangles.push_back(group);
}

} // namespace blast::solid
