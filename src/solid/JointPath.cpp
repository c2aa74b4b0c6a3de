#include "blast/solid/JointPath.h"

#include "blast/core/Error.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace blast::solid {
namespace {

double distanceToSegment(std::array<double, 2> p, const Joint &joint) {
  const double dx = joint.to[0] - joint.from[0], dy = joint.to[1] - joint.from[1];
  const double squared = dx * dx + dy * dy;
  const double t =
      squared > 0.0
          ? std::clamp(((p[0] - joint.from[0]) * dx + (p[1] - joint.from[1]) * dy) / squared, 0.0, 1.0)
          : 0.0;
  return std::hypot(p[0] - joint.from[0] - t * dx, p[1] - joint.from[1] - t * dy);
}

} // namespace

std::vector<int> jointPath(const MeshEdges &edges, std::span<const double> nodes, const Joint &joint) {
  const std::size_t nodeCount = nodes.size() / 2;
  const auto point = [&](int n) {
    return std::array<double, 2>{nodes[2 * static_cast<std::size_t>(n)],
                                 nodes[2 * static_cast<std::size_t>(n) + 1]};
  };
  const auto nearest = [&](std::array<double, 2> p) {
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t n = 0; n < nodeCount; ++n) {
      const double d = std::hypot(nodes[2 * n] - p[0], nodes[2 * n + 1] - p[1]);
      if (d < bestDistance) {
        bestDistance = d;
        best = static_cast<int>(n);
      }
    }
    return best;
  };
  const int start = nearest(joint.from);
  const int goal = nearest(joint.to);
  if (start < 0 || start == goal) {
    throw Error("joint: its two ends are nearest to one node of the mesh (a joint needs at least one edge)");
  }
  // Interior edges by node.
  std::vector<std::vector<std::pair<int, int>>> neighbours(nodeCount); // (node, edge)
  for (std::size_t e = 0; e < edges.edgeTriangle.size(); ++e) {
    if (edges.edgeTriangle[e][1] < 0) {
      continue;
    }
    const auto ends = edges.nodes(edges.edgeTriangle[e][0], edges.edgeLocal[e][0]);
    neighbours[static_cast<std::size_t>(ends[0])].emplace_back(ends[1], static_cast<int>(e));
    neighbours[static_cast<std::size_t>(ends[1])].emplace_back(ends[0], static_cast<int>(e));
  }
  // Dijkstra from the start.
  std::vector<double> cost(nodeCount, std::numeric_limits<double>::infinity());
  std::vector<int> via(nodeCount, -1); // the edge the cheapest path arrives by
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[static_cast<std::size_t>(start)] = 0.0;
  open.emplace(0.0, start);
  while (!open.empty()) {
    const auto [c, n] = open.top();
    open.pop();
    if (n == goal) {
      break;
    }
    if (c > cost[static_cast<std::size_t>(n)]) {
      continue;
    }
    const auto p = point(n);
    for (const auto &[m, e] : neighbours[static_cast<std::size_t>(n)]) {
      const auto q = point(m);
      const double length = std::hypot(q[0] - p[0], q[1] - p[1]);
      const double offset = distanceToSegment({0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])}, joint) / length;
      const double next = c + length * (1.0 + offset * offset);
      if (next < cost[static_cast<std::size_t>(m)]) {
        cost[static_cast<std::size_t>(m)] = next;
        via[static_cast<std::size_t>(m)] = e;
        open.emplace(next, m);
      }
    }
  }
  if (via[static_cast<std::size_t>(goal)] < 0) {
    throw Error("joint: no chain of interior mesh edges joins its two ends");
  }
  std::vector<int> path;
  for (int n = goal; n != start;) {
    const int e = via[static_cast<std::size_t>(n)];
    path.push_back(e);
    const auto ends = edges.nodes(edges.edgeTriangle[static_cast<std::size_t>(e)][0],
                                  edges.edgeLocal[static_cast<std::size_t>(e)][0]);
    n = ends[0] == n ? ends[1] : ends[0];
  }
  std::reverse(path.begin(), path.end());
  return path;
}

} // namespace blast::solid
