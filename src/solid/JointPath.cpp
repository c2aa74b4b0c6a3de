#include "blast/solid/JointPath.h"

#include "blast/core/Error.h"
#include "blast/core/NumberText.h"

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
    throw Error(
        "joint: its two ends are nearest to one node of the mesh (a joint needs at least one edge: are its "
        "ends closer than an element, or both outside the body?)");
  }
  // Interior edges by node; the boundary's nodes, and the longest edge at each node.
  std::vector<std::vector<std::pair<int, int>>> neighbours(nodeCount); // (node, edge)
  std::vector<char> onBoundary(nodeCount, 0);
  std::vector<double> longest(nodeCount, 0.0);
  for (std::size_t e = 0; e < edges.edgeTriangle.size(); ++e) {
    const auto ends = edges.nodes(edges.edgeTriangle[e][0], edges.edgeLocal[e][0]);
    const auto p = point(ends[0]), q = point(ends[1]);
    for (const int n : ends) {
      longest[static_cast<std::size_t>(n)] =
          std::max(longest[static_cast<std::size_t>(n)], std::hypot(q[0] - p[0], q[1] - p[1]));
    }
    if (edges.edgeTriangle[e][1] < 0) {
      onBoundary[static_cast<std::size_t>(ends[0])] = 1;
      onBoundary[static_cast<std::size_t>(ends[1])] = 1;
      continue;
    }
    neighbours[static_cast<std::size_t>(ends[0])].emplace_back(ends[1], static_cast<int>(e));
    neighbours[static_cast<std::size_t>(ends[1])].emplace_back(ends[0], static_cast<int>(e));
  }
  // Each end within an element of its node: an end far outside the body is a mistake.
  for (const auto &[end, node] : {std::pair{joint.from, start}, std::pair{joint.to, goal}}) {
    const auto at = point(node);
    const double off = std::hypot(at[0] - end[0], at[1] - end[1]);
    if (off > longest[static_cast<std::size_t>(node)]) {
      throw Error("joint: its end (" + numberText(end[0]) + ", " + numberText(end[1]) + ") m lies " +
                  numberText(off) +
                  " m from the nearest node of the mesh, more than an element (outside the body?)");
    }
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
      if (onBoundary[static_cast<std::size_t>(m)] != 0 && m != goal) {
        continue; // a cut through a boundary node would part the body there
      }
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
  double chain = 0.0;
  for (int n = goal; n != start;) {
    const int e = via[static_cast<std::size_t>(n)];
    path.push_back(e);
    const auto ends = edges.nodes(edges.edgeTriangle[static_cast<std::size_t>(e)][0],
                                  edges.edgeLocal[static_cast<std::size_t>(e)][0]);
    const int next = ends[0] == n ? ends[1] : ends[0];
    const auto p = point(n), q = point(next);
    chain += std::hypot(q[0] - p[0], q[1] - p[1]);
    n = next;
  }
  const double line = std::hypot(joint.to[0] - joint.from[0], joint.to[1] - joint.from[1]);
  const double slack = longest[static_cast<std::size_t>(start)] + longest[static_cast<std::size_t>(goal)];
  if (chain > 1.5 * line + slack) {
    throw Error("joint: the chain of interior mesh edges between its ends is " + numberText(chain) +
                " m long against the line's " + numberText(line) +
                " m (a hole or the body's edge in the way)");
  }
  std::reverse(path.begin(), path.end());
  return path;
}

} // namespace blast::solid
