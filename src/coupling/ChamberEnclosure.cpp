#include "blast/coupling/ChamberEnclosure.h"

#include "blast/core/Error.h"

#include <cmath>
#include <numbers>
#include <unordered_map>

namespace blast::coupling {

ChamberEnclosure::ChamberEnclosure(const solid::SolidModel &solid, std::string boundary, BoundaryPart part)
    : boundary_(std::move(boundary)), group_(solid.boundaryGroup(boundary_)), part_(part) {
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
  const auto reference = solid.referencePositions();
  owned_.resize(faces.size());
  bool any = false;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto [a, b] = faces[f];
    owned_[f] = part_.contains(0.5 * (reference[2 * a] + reference[2 * b]),
                               0.5 * (reference[2 * a + 1] + reference[2 * b + 1]))
                    ? 1
                    : 0;
    any = any || owned_[f] != 0;
  }
  if (!any) {
    throw Error("coupling: no face of boundary '" + boundary_ + "' lies in the part given for the chamber");
  }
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
  // The chain as a polygon: each face, and the chord that closes it at a crack mouth (or along
  // the axis). The gas lies on the right of each face (the material on its left).
  struct Vertex {
    double x, y, u, v;
  };
  std::vector<Vertex> polygon;
  polygon.reserve(2 * order_.size());
  const auto vertex = [&](int n) { return Vertex{x[2 * n], x[2 * n + 1], v[2 * n], v[2 * n + 1]}; };
  const std::size_t n = order_.size();
  for (std::size_t k = 0; k < n; ++k) {
    const auto &face = faces[order_[k]];
    polygon.push_back(vertex(face[0]));
    const int next = faces[order_[(k + 1) % n]][0];
    if (next != face[1]) {
      polygon.push_back(vertex(face[1]));
    }
  }
  if (!part_.whole()) {
    // Sutherland-Hodgman against the two planes of the part; a cut point moves with the face.
    const auto clip = [&](double bound, double sign) {
      std::vector<Vertex> out;
      const auto coordinate = [&](const Vertex &p) { return part_.axis == 0 ? p.x : p.y; };
      const auto inside = [&](const Vertex &p) { return sign * (coordinate(p) - bound) <= 0.0; };
      for (std::size_t k = 0; k < polygon.size(); ++k) {
        const Vertex &p = polygon[k];
        const Vertex &q = polygon[(k + 1) % polygon.size()];
        if (inside(p)) {
          out.push_back(p);
        }
        if (inside(p) != inside(q)) {
          const double s = (bound - coordinate(p)) / (coordinate(q) - coordinate(p));
          out.push_back(
              {p.x + s * (q.x - p.x), p.y + s * (q.y - p.y), p.u + s * (q.u - p.u), p.v + s * (q.v - p.v)});
        }
      }
      polygon = std::move(out);
    };
    if (std::isfinite(part_.max)) {
      clip(part_.max, 1.0);
    }
    if (std::isfinite(part_.min)) {
      clip(part_.min, -1.0);
    }
  }
  double sum = 0.0;
  double sumRate = 0.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Vertex &p = polygon[k];
    const Vertex &q = polygon[(k + 1) % polygon.size()];
    if (!axisymmetric) {
      sum -= 0.5 * (p.x * q.y - q.x * p.y);
      sumRate -= 0.5 * (p.u * q.y + p.x * q.v - q.u * p.y - q.x * p.v);
      continue;
    }
    const double s = p.x * p.x + p.x * q.x + q.x * q.x;
    const double sRate = 2.0 * p.x * p.u + p.u * q.x + p.x * q.u + 2.0 * q.x * q.u;
    sum -= 2.0 * std::numbers::pi * (q.y - p.y) * s / 6.0;
    sumRate -= 2.0 * std::numbers::pi * ((q.v - p.v) * s + (q.y - p.y) * sRate) / 6.0;
  }
  const double thickness = axisymmetric ? 1.0 : solid.settings().thickness;
  return {sum * thickness, sumRate * thickness};
}

} // namespace blast::coupling
