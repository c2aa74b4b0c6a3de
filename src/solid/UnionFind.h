#pragma once
// Union-find over indices 0..n-1 in a parent vector (path halving; the smaller index is the root),
// shared by the node splitting and the crack graph.
#include <algorithm>
#include <vector>

namespace blast::solid::detail {

inline int findRoot(std::vector<int> &parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

inline void unite(std::vector<int> &parent, int a, int b) {
  a = findRoot(parent, a);
  b = findRoot(parent, b);
  if (a != b) {
    parent[std::max(a, b)] = std::min(a, b);
  }
}

} // namespace blast::solid::detail
