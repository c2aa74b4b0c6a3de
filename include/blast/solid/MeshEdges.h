#pragma once
// The edges of a triangle mesh as SolidModel keeps them, for the pieces that read them
// (CrackInitiation, the crack network).
#include <array>
#include <span>

namespace blast::solid {

struct MeshEdges {
  std::span<const std::array<int, 3>> triangles;    // node ids per triangle
  std::span<const std::array<int, 3>> triangleEdge; // edge ids per triangle (local edge k: nodes k, k+1)
  std::span<const std::array<int, 2>> edgeTriangle; // the one or two triangles of an edge (-1: boundary)
  std::span<const std::array<int, 2>> edgeLocal;    // the edge's local index in each
  std::span<const int> edgeInterface;               // -1 while intact

  // The nodes of a triangle's local edge, in the triangle's order.
  [[nodiscard]] std::array<int, 2> nodes(int triangle, int local) const {
    return {triangles[triangle][local], triangles[triangle][(local + 1) % 3]};
  }
};

} // namespace blast::solid
