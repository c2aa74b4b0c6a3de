#pragma once
// Pre-existing cracks: rock joints, bedding planes, a pre-split plane. A joint is a straight line
// given in the model; the solid cuts the chain of interior mesh edges that follows it before the
// run starts, as cracks without cohesion (their faces meet only in contact). In FEM/DEM a crack
// runs along element edges, so a joint on a mesh without edges along its line is the chain of
// edges closest to it, within about an element of the line.
#include "blast/solid/MeshEdges.h"

#include <array>
#include <span>
#include <vector>

namespace blast::solid {

struct Joint {
  std::array<double, 2> from{}; // m
  std::array<double, 2> to{};   // m
};

// The interior edges (ids of `edges`) of the cheapest path over the mesh's edges from the node
// nearest `from` to the node nearest `to`. An edge costs its length times 1 + (d / L)^2, d the
// distance of its middle from the joint's segment and L its length: edges along the line cost their
// length, an edge one length off it twice that (a heavier weight hugs the line with a zigzag up to
// 1.5 times as long; this one keeps the chain within an element of the line and ~10 % longer). `nodes`: x, y
// per node. The chain passes no boundary node but its ends (a cut through one would part the body
// there). Throws if the two ends are one node, an end lies more than an element from its node, no
// interior path joins them, or the chain is longer than 1.5 times the line plus an element at each
// end.
[[nodiscard]] std::vector<int> jointPath(const MeshEdges &edges, std::span<const double> nodes,
                                         const Joint &joint);

} // namespace blast::solid
