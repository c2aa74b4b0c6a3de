#pragma once
// The connectivity of a FEM/DEM mesh as it cracks. Edges have one triangle (boundary) or two
// (interior); each node has its fan of triangles; boundary faces belong to named groups. When an
// edge fails (edgeInterface >= 0), its end nodes' fans split into the groups of triangles still
// joined across intact edges, and every group but the first moves to a copy of the node (Munjiza,
// The Combined Finite-Discrete Element Method, 2004, ch. 2: the crack opens between the copies).
// `version` counts failed edges and split nodes, so that what is derived from the topology (the
// crack network, the contact surface) is rebuilt only when it changed.
#include "blast/solid/Mesh.h"
#include "blast/solid/MeshEdges.h"

#include <array>
#include <cstdint>
#include <vector>

namespace blast::solid {

struct Topology {
  std::vector<std::array<int, 3>> triangles; // current node ids (copies included)
  std::vector<std::array<int, 2>> edgeTriangle, edgeLocal;
  std::vector<std::array<int, 3>> triangleEdge;
  std::vector<int> edgeInterface; // -1 intact, else the index of its cohesive interface
  std::vector<std::vector<int>> nodeTriangles;
  std::vector<int> boundaryEdgeGroup;                      // group of an edge on a named boundary, else -1
  std::vector<std::vector<std::array<int, 2>>> groupFaces; // per group: (triangle, local edge)
  std::vector<std::vector<int>> meshNodeGroups;            // boundary groups of each mesh node
  std::vector<int> meshNode;                               // the mesh node each node was copied from
  std::uint64_t version = 0;

  // The edges, fans and boundary groups of a mesh, no edge failed. Throws blast::Error for an edge
  // shared by more than two triangles.
  static Topology build(const Mesh &mesh);

  [[nodiscard]] MeshEdges edges() const {
    return {triangles, triangleEdge, edgeTriangle, edgeLocal, edgeInterface};
  }
  // The nodes of a triangle's local edge, in the triangle's order.
  [[nodiscard]] std::array<int, 2> edgeNodes(int triangle, int local) const {
    return {triangles[triangle][local], triangles[triangle][(local + 1) % 3]};
  }
  // The groups of `node`'s fan still joined across intact edges (one group: nothing to split).
  [[nodiscard]] std::vector<std::vector<int>> fanGroups(int node) const;
  // `node` keeps the triangles of `keep`; those of `group` move to node `copy` (a new id, its
  // fan that group).
  void moveToCopy(int node, int copy, const std::vector<int> &keep, const std::vector<int> &group);
};

} // namespace blast::solid
