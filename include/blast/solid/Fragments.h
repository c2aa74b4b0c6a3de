#pragma once
// Fragments of a cracking FEM/DEM mesh: the connected components of triangles over unbroken
// edges (two triangles are joined when they share an edge that has not failed). Recompute with
// compute() whenever an edge breaks; ids are numbered in the order of each fragment's lowest
// triangle index, so they stay the same from one recomputation to the next while the fragments
// do not change.
#include "blast/solid/MeshEdges.h"

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace blast::solid {

// Mass and motion of one fragment from the lumped node masses (kg; per unit thickness in plane
// strain, ring masses in axisymmetry, where the centre is the mass-weighted centroid in (r, z)).
struct FragmentMotion {
  double mass = 0.0;                // kg
  std::array<double, 2> centre{};   // centre of mass, m
  std::array<double, 2> velocity{}; // velocity of the centre of mass (momentum / mass), m/s
  std::array<double, 2> momentum{}; // kg m/s
  std::size_t triangles = 0;
  std::size_t nodes = 0;
};

class Fragments {
public:
  // `triangles`: node ids (in [0, nodeCount)) of every triangle. Triangles sharing an edge (the
  // same two node ids) are joined unless the pair is listed in `brokenTrianglePairs` (a failed
  // edge whose nodes have not been duplicated yet; after duplication the two triangles no longer
  // share the edge and need not be listed). Pairs in `joinedTrianglePairs` are joined although they
  // share no edge: a cracked edge whose nodes were split but whose cohesive law still holds the two
  // sides together. Pairs may be given in either order. Throws blast::Error for node ids outside
  // [0, nodeCount) or triangle ids out of range.
  static Fragments compute(std::span<const std::array<int, 3>> triangles,
                           std::span<const std::array<int, 2>> brokenTrianglePairs, std::size_t nodeCount,
                           std::span<const std::array<int, 2>> joinedTrianglePairs = {});

  // The same from a mesh's edge table, without matching node ids: triangles are joined across every
  // inner edge e unless separated[e] != 0. Node fragments are by the triangles' current node ids.
  static Fragments compute(const MeshEdges &edges, std::span<const char> separated, std::size_t nodeCount);

  [[nodiscard]] std::size_t count() const { return count_; }
  [[nodiscard]] int ofTriangle(std::size_t triangle) const { return triangleFragment_[triangle]; }
  [[nodiscard]] std::span<const int> triangleFragment() const { return triangleFragment_; }
  // A node's fragment: that of the lowest-numbered triangle using it (a node shared by two
  // fragments, at a crack not yet split there, counts once); -1 for a node no triangle uses.
  [[nodiscard]] int ofNode(std::size_t node) const { return nodeFragment_[node]; }
  [[nodiscard]] std::span<const int> nodeFragment() const { return nodeFragment_; }

  // Per-fragment mass, centre and velocity. `nodeMass` has one value per node, `positions` and
  // `velocities` two (x0, y0, x1, y1, ...). Each node's mass counts in its ofNode() fragment only,
  // so the fragment masses and momenta add up to the mesh's exactly.
  [[nodiscard]] std::vector<FragmentMotion> motion(std::span<const double> nodeMass,
                                                   std::span<const double> positions,
                                                   std::span<const double> velocities) const;

private:
  template <class Sets>
  static Fragments number(Sets &sets, std::span<const std::array<int, 3>> triangles, std::size_t nodeCount);

  std::size_t count_ = 0;
  std::vector<int> triangleFragment_;
  std::vector<int> nodeFragment_;
};

} // namespace blast::solid
