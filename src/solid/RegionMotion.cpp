#include "blast/solid/RegionMotion.h"

#include <cstddef>

namespace blast::solid {

std::vector<RegionMotion> regionMotions(const SolidModel &model) {
  const Mesh &mesh = model.mesh();
  const auto triangles = model.triangles();
  const auto eroded = model.erodedTriangles();
  const auto isEroded = [&](std::size_t t) { return t < eroded.size() && eroded[t] != 0; };
  // The groups that triangles lie in, in group order.
  std::vector<char> isRegion(mesh.groupNames.size(), 0);
  for (const int group : mesh.triangleRegion) {
    if (group >= 0) {
      isRegion[static_cast<std::size_t>(group)] = 1;
    }
  }
  std::vector<int> regionOfGroup(mesh.groupNames.size(), -1);
  std::vector<RegionMotion> out;
  for (std::size_t g = 0; g < isRegion.size(); ++g) {
    if (isRegion[g] != 0) {
      regionOfGroup[g] = static_cast<int>(out.size());
      out.push_back({mesh.groupNames[g]});
    }
  }
  std::vector<int> share(model.nodeCount(), 0); // triangles of a region at each node
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (mesh.triangleRegion[t] >= 0 && !isEroded(t)) {
      for (const int n : triangles[t]) {
        ++share[static_cast<std::size_t>(n)];
      }
    }
  }
  const auto x = model.positions();
  const auto reference = model.referencePositions();
  const auto v = model.velocities();
  const auto mass = model.masses();
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const int group = mesh.triangleRegion[t];
    if (group < 0 || isEroded(t)) {
      continue;
    }
    RegionMotion &region = out[static_cast<std::size_t>(regionOfGroup[static_cast<std::size_t>(group)])];
    for (const int node : triangles[t]) {
      const auto n = static_cast<std::size_t>(node);
      const double m = mass[n] / share[n];
      region.mass += m;
      region.kineticEnergy += 0.5 * m * (v[2 * n] * v[2 * n] + v[2 * n + 1] * v[2 * n + 1]);
      for (std::size_t d = 0; d < 2; ++d) {
        region.velocity[d] += m * v[2 * n + d];
        region.displacement[d] += m * (x[2 * n + d] - reference[2 * n + d]);
      }
    }
  }
  for (auto &region : out) {
    if (region.mass > 0.0) {
      for (std::size_t d = 0; d < 2; ++d) {
        region.velocity[d] /= region.mass;
        region.displacement[d] /= region.mass;
      }
    }
  }
  return out;
}

} // namespace blast::solid
