#pragma once
// Fritsch-Carlson limiting of the node slopes of a cubic Hermite table: the interpolant is then
// monotone on every interval where the data are (Fritsch & Carlson, SIAM J. Numer. Anal. 17,
// 1980). Shared by the perfect-gas and the real-gas flux tables.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace blast::gas::detail {

// One interval with secant `delta` (the slopes' unit): (alpha, beta) = slopes / delta clipped to
// >= 0 and pulled onto the circle of radius 3 when outside it.
inline void limitSlopes(double delta, double &slopeLeft, double &slopeRight) {
  if (delta == 0.0) {
    slopeLeft = 0.0;
    slopeRight = 0.0;
    return;
  }
  double alpha = std::max(slopeLeft / delta, 0.0);
  double beta = std::max(slopeRight / delta, 0.0);
  const double norm = alpha * alpha + beta * beta;
  if (norm > 9.0) {
    const double tau = 3.0 / std::sqrt(norm);
    alpha *= tau;
    beta *= tau;
  }
  slopeLeft = alpha * delta;
  slopeRight = beta * delta;
}

// Every interval of `nodes` (value and slope members, equal spacing); a node shared by two
// intervals keeps the smaller slope, so both limits hold.
template <class Node>
void limitMonotone(std::vector<Node> &nodes, double spacing, double Node::*value, double Node::*slope) {
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
    const double delta = (nodes[i + 1].*value - nodes[i].*value) / spacing;
    double left = nodes[i].*slope;
    double right = nodes[i + 1].*slope;
    limitSlopes(delta, left, right);
    nodes[i].*slope = std::min(nodes[i].*slope, left);
    nodes[i + 1].*slope = std::min(nodes[i + 1].*slope, right);
  }
}

} // namespace blast::gas::detail
