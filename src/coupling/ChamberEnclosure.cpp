#include "blast/coupling/ChamberEnclosure.h"

#include "blast/core/Error.h"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <unordered_map>

namespace blast::coupling {

namespace {

// The faces of a boundary in chain order, chained by their mesh nodes (stable when cracks
// duplicate nodes later); an open chain starts where no face ends.
std::vector<int> chainOrder(const solid::SolidModel &solid, const std::string &boundary) {
  const auto faces = solid.boundaryFaces(boundary);
  if (solid.boundaryGroup(boundary) < 0 || faces.empty()) {
    throw Error("coupling: the solid has no boundary named '" + boundary + "'");
  }
  const auto meshNode = solid.meshNodes();
  std::unordered_map<int, int> faceStartingAt;
  std::unordered_map<int, int> endsHere;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const int a = meshNode[faces[f][0]];
    if (!faceStartingAt.emplace(a, static_cast<int>(f)).second) {
      throw Error("coupling: boundary '" + boundary + "' branches at a node (two faces start there)");
    }
    endsHere[meshNode[faces[f][1]]] = static_cast<int>(f);
  }
  int start = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (endsHere.find(meshNode[faces[f][0]]) == endsHere.end()) {
      start = static_cast<int>(f);
      break;
    }
  }
  std::vector<int> order;
  std::vector<char> used(faces.size(), 0);
  for (int f = start; f >= 0 && used[f] == 0;) {
    used[f] = 1;
    order.push_back(f);
    const auto next = faceStartingAt.find(meshNode[faces[f][1]]);
    f = next == faceStartingAt.end() ? -1 : next->second;
  }
  if (order.size() != faces.size()) {
    throw Error("coupling: boundary '" + boundary + "' is not one chain of faces (" +
                std::to_string(faces.size() - order.size()) + " faces left over)");
  }
  return order;
}

bool onAxis(std::span<const double> x, int node) {
  return std::abs(x[2 * node]) <= 1e-9 * (1.0 + std::abs(x[2 * node + 1]));
}

} // namespace

ChamberEnclosure::ChamberEnclosure(const solid::SolidModel &solid, std::string boundary, BoundaryPart part,
                                   std::string piston)
    : boundary_(std::move(boundary)), group_(solid.boundaryGroup(boundary_)), part_(part),
      piston_(std::move(piston)) {
  order_ = chainOrder(solid, boundary_);
  const auto faces = solid.boundaryFaces(boundary_);
  const auto meshNode = solid.meshNodes();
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
  if (!piston_.empty()) {
    if (!part_.whole()) {
      throw Error("coupling: a chamber closed by a piston takes its whole boundary (no `part`)");
    }
    pistonOrder_ = chainOrder(solid, piston_);
    const auto pistonFaces = solid.boundaryFaces(piston_);
    const int pistonStart = pistonFaces[pistonOrder_.front()][0];
    const int corner = pistonFaces[pistonOrder_.back()][1];
    if (onAxis(x, first) || !onAxis(x, last) || !onAxis(x, pistonStart) || onAxis(x, corner)) {
      throw Error("coupling: with a piston, boundary '" + boundary_ +
                  "' must run from its open end to the axis (x = 0) and piston '" + piston_ +
                  "' from the axis to the boundary (each with its material on the left)");
    }
    if (!(x[2 * corner + 1] < x[2 * first + 1])) {
      throw Error("coupling: piston '" + piston_ + "' must start inside boundary '" + boundary_ +
                  "' (below its open end, y)");
    }
    return;
  }
  const bool closed = meshNode[first] == meshNode[last];
  if (!closed) {
    const bool axisymmetric = solid.settings().analysis == solid::Analysis::Axisymmetric;
    if (!axisymmetric || !onAxis(x, first) || !onAxis(x, last)) {
      throw Error("coupling: boundary '" + boundary_ + "' is not a closed chain of faces" +
                  (axisymmetric ? " and its ends are not on the axis" : std::string()));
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
  const auto vertex = [&](int n) { return Vertex{x[2 * n], x[2 * n + 1], v[2 * n], v[2 * n + 1]}; };
  // A chain's vertices: each face's start, and its end where the next face does not start there
  // (a crack mouth, the open end of a chain).
  const auto chain = [&](const std::vector<std::array<int, 2>> &chainFaces, const std::vector<int> &order) {
    std::vector<Vertex> out;
    out.reserve(2 * order.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      const auto &face = chainFaces[order[k]];
      out.push_back(vertex(face[0]));
      if (chainFaces[order[(k + 1) % order.size()]][0] != face[1]) {
        out.push_back(vertex(face[1]));
      }
    }
    return out;
  };
  std::vector<Vertex> polygon = chain(faces, order_);
  if (!piston_.empty()) {
    // The boundary from its open end to the axis; ahead of the piston's corner it is cut away.
    const auto pistonFaces = solid.boundaryFaces(piston_);
    const Vertex corner = vertex(pistonFaces[pistonOrder_.back()][1]);
    const Vertex open = polygon.front();
    std::vector<Vertex> closed;
    if (corner.y < open.y) {
      closed = chain(pistonFaces, pistonOrder_); // open: it ends at the corner
      std::size_t i = 0;
      while (i < polygon.size() && polygon[i].y > corner.y) {
        ++i;
      }
      if (i > 0 && i < polygon.size()) {
        // The cut point slides along the wall with the corner.
        const Vertex &p = polygon[i - 1];
        const Vertex &q = polygon[i];
        const double s = (corner.y - p.y) / (q.y - p.y);
        closed.push_back({p.x + s * (q.x - p.x), corner.y, p.u + s * (q.u - p.u), corner.v});
      }
      closed.insert(closed.end(), polygon.begin() + static_cast<std::ptrdiff_t>(i), polygon.end());
    } else {
      // The piston has left: the boundary closed across its open end, down to the axis.
      closed = polygon;
      closed.push_back({0.0, open.y, 0.0, open.v});
    }
    polygon = std::move(closed);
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

double ChamberEnclosure::pistonCorner(const solid::SolidModel &solid) const {
  if (piston_.empty()) {
    return std::numeric_limits<double>::infinity();
  }
  const auto faces = solid.boundaryFaces(piston_);
  return solid.positions()[2 * faces[pistonOrder_.back()][1] + 1];
}

double ChamberEnclosure::openEnd(const solid::SolidModel &solid) const {
  return solid.positions()[2 * solid.boundaryFaces(boundary_)[order_.front()][0] + 1];
}

} // namespace blast::coupling
