#include "blast/coupling/ChamberEnclosure.h"

#include "blast/core/Error.h"

#include <cmath>
#include <numbers>
#include <unordered_map>

namespace blast::coupling {

ChamberEnclosure::ChamberEnclosure(const solid::SolidModel &solid, std::string boundary)
    : boundary_(std::move(boundary)), group_(solid.boundaryGroup(boundary_)) {
  const auto faces = solid.boundaryFaces(boundary_);
  if (group_ < 0 || faces.empty()) {
    throw Error("coupling: the solid has no boundary named '" + boundary_ + "'");
  }
  // Chain the faces by their mesh nodes (stable when cracks duplicate nodes later).
  const auto meshNode = solid.meshNodes();
  std::unordered_map<int, int> faceStartingAt;
  std::unordered_map<int, int> endsHere;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const int a = meshNode[faces[f][0]];
    if (!faceStartingAt.emplace(a, static_cast<int>(f)).second) {
      throw Error("coupling: boundary '" + boundary_ + "' branches at a node (two faces start there)");
    }
    endsHere[meshNode[faces[f][1]]] = static_cast<int>(f);
  }
  // Start where no face ends (an open chain on the axis), else anywhere on the loop.
  int start = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (endsHere.find(meshNode[faces[f][0]]) == endsHere.end()) {
      start = static_cast<int>(f);
      break;
    }
  }
  std::vector<char> used(faces.size(), 0);
  for (int f = start; f >= 0 && used[f] == 0;) {
    used[f] = 1;
    order_.push_back(f);
    const auto next = faceStartingAt.find(meshNode[faces[f][1]]);
    f = next == faceStartingAt.end() ? -1 : next->second;
  }
  if (order_.size() != faces.size()) {
    throw Error("coupling: boundary '" + boundary_ + "' is not one chain of faces (" +
                std::to_string(faces.size() - order_.size()) + " faces left over)");
  }
  const auto x = solid.positions();
  const int first = faces[order_.front()][0];
  const int last = faces[order_.back()][1];
  const bool closed = meshNode[first] == meshNode[last];
  if (!closed) {
    const bool onAxis = solid.settings().analysis == solid::Analysis::Axisymmetric;
    const double tolerance = 1e-9 * (1.0 + std::abs(x[2 * first + 1]) + std::abs(x[2 * last + 1]));
    if (!onAxis || std::abs(x[2 * first]) > tolerance || std::abs(x[2 * last]) > tolerance) {
      throw Error("coupling: boundary '" + boundary_ + "' is not a closed chain of faces" +
                  (onAxis ? " and its ends are not on the axis" : std::string()));
    }
  }
}

Enclosure ChamberEnclosure::measure(const solid::SolidModel &solid) const {
  const auto faces = solid.boundaryFaces(boundary_);
  const auto x = solid.positions();
  const auto v = solid.velocities();
  const bool axisymmetric = solid.settings().analysis == solid::Analysis::Axisymmetric;
  double sum = 0.0;
  double sumRate = 0.0;
  // One segment p -> q of the chain: the faces and the chords that close it at crack mouths.
  // The gas lies on the right of each face (the material on its left), hence the minus signs.
  const auto segment = [&](int p, int q) {
    const double px = x[2 * p], py = x[2 * p + 1], qx = x[2 * q], qy = x[2 * q + 1];
    const double pu = v[2 * p], pv = v[2 * p + 1], qu = v[2 * q], qv = v[2 * q + 1];
    if (!axisymmetric) {
      sum -= 0.5 * (px * qy - qx * py);
      sumRate -= 0.5 * (pu * qy + px * qv - qu * py - qx * pv);
      return;
    }
    const double s = px * px + px * qx + qx * qx;
    const double sRate = 2.0 * px * pu + pu * qx + px * qu + 2.0 * qx * qu;
    sum -= 2.0 * std::numbers::pi * (qy - py) * s / 6.0;
    sumRate -= 2.0 * std::numbers::pi * ((qv - pv) * s + (qy - py) * sRate) / 6.0;
  };
  const std::size_t n = order_.size();
  for (std::size_t k = 0; k < n; ++k) {
    const auto &face = faces[order_[k]];
    segment(face[0], face[1]);
    const int next = faces[order_[(k + 1) % n]][0];
    if (next != face[1]) {
      segment(face[1], next); // across a crack mouth, or along the axis
    }
  }
  const double thickness = axisymmetric ? 1.0 : solid.settings().thickness;
  return {sum * thickness, sumRate * thickness};
}

} // namespace blast::coupling
