#pragma once
// Which failed edges form which crack, kept from one call to the next: a run only adds failed
// edges (and splits nodes), so faces only join cracks and cracks only merge. `extend` takes the
// failed edges as they are now, the earlier ones in the same order, and rebuilds only the cracks
// that new faces reached; the result equals crackTopology's on the same edges (the faces' geometry
// is left as the last measureCracks set it).
#include "blast/solid/CrackNetwork.h"

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace blast::solid {

class CrackTopology {
public:
  // failedEdges[i]: the mesh edge of failed edge i. `origins` must be the same at every call
  // since the last reset (another set of origins orders every crack anew: reset first).
  const CrackNetwork &extend(std::span<const int> failedEdges, const MeshEdges &edges,
                             std::span<const int> meshNode, std::span<const std::vector<int>> meshNodeGroups,
                             std::span<const int> origins);
  void reset(); // forget every face: the next extend builds all anew
  [[nodiscard]] const CrackNetwork &network() const { return network_; }
  [[nodiscard]] CrackNetwork &network() { return network_; }

private:
  void addFaces(std::span<const int> failedEdges, std::span<const int> meshNode);
  void extendCracks(std::span<const int> failedEdges, std::span<const int> meshNode,
                    std::span<const std::vector<int>> meshNodeGroups, std::span<const int> origins);
  void orderCrack(Crack &crack, std::span<const std::vector<int>> meshNodeGroups,
                  std::span<const int> origins);

  CrackNetwork network_;
  std::vector<std::array<int, 2>> meshOf_;    // the mesh nodes of each face's first side
  std::vector<std::vector<int>> facesAtMesh_; // per mesh node, its faces in increasing order
  std::vector<int> parent_;                   // union-find over the faces (the smallest is the root)
  std::vector<int> distance_;                 // hops from the crack's origin faces
};

// Which failed edges form which crack: faces (the node pairs of both sides of each failed edge)
// that share a mesh node belong to one crack; each crack lists the boundary groups its faces
// touch and its faces ordered outwards from the first of them (breadth-first over shared mesh
// nodes). `failedEdges[i]` is the mesh edge of failed edge i; the geometry is left at zero
// (measureCracks). `origins`: boundary groups the order starts from by preference. The graph a
// CrackTopology extended to these edges builds, in one call.
[[nodiscard]] CrackNetwork crackTopology(std::span<const int> failedEdges, const MeshEdges &edges,
                                         std::span<const int> meshNode,
                                         std::span<const std::vector<int>> meshNodeGroups,
                                         std::span<const int> origins = {});

} // namespace blast::solid
