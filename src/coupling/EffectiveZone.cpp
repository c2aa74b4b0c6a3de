#include "blast/coupling/EffectiveZone.h"

#include "blast/core/Error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <sstream>
#include <string>

namespace blast::coupling {
namespace {

using Point = std::array<double, 2>;

// Twice the signed area of the triangle p q r (> 0: counter-clockwise).
double orientation(const Point &p, const Point &q, const Point &r) {
  return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
}

// Whether the closed segments a-b and c-d have a point in common (touching counts).
bool segmentsMeet(const Point &a, const Point &b, const Point &c, const Point &d) {
  const double d1 = orientation(c, d, a), d2 = orientation(c, d, b);
  const double d3 = orientation(a, b, c), d4 = orientation(a, b, d);
  if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) &&
      ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))) {
    return true;
  }
  const auto onSegment = [](const Point &p, const Point &q, const Point &r) { // r on p-q, given collinear
    return std::min(p[0], q[0]) <= r[0] && r[0] <= std::max(p[0], q[0]) && std::min(p[1], q[1]) <= r[1] &&
           r[1] <= std::max(p[1], q[1]);
  };
  return (d1 == 0.0 && onSegment(c, d, a)) || (d2 == 0.0 && onSegment(c, d, b)) ||
         (d3 == 0.0 && onSegment(a, b, c)) || (d4 == 0.0 && onSegment(a, b, d));
}

std::string pointText(const Point &p) {
  std::ostringstream out;
  out << "(" << p[0] << ", " << p[1] << ")";
  return out.str();
}

} // namespace

EffectiveZone EffectiveZone::everywhere() {
  return {};
}

EffectiveZone EffectiveZone::circle(std::array<double, 2> center, double radius) {
  if (!(radius > 0.0)) {
    throw Error("effective zone: the radius must be > 0 m");
  }
  EffectiveZone zone;
  zone.shape_ = Shape::circle;
  zone.center_ = center;
  zone.radius_ = radius;
  zone.bounds_ = {center[0] - radius, center[1] - radius, center[0] + radius, center[1] + radius};
  return zone;
}

EffectiveZone EffectiveZone::rectangle(std::array<double, 2> lower, std::array<double, 2> upper) {
  if (!(upper[0] > lower[0] && upper[1] > lower[1])) {
    throw Error("effective zone: the upper corner must lie above and right of the lower one");
  }
  EffectiveZone zone;
  zone.shape_ = Shape::rectangle;
  zone.vertices_ = {lower, upper};
  zone.rectangleCorners_ = {lower, {upper[0], lower[1]}, upper, {lower[0], upper[1]}};
  zone.bounds_ = {lower[0], lower[1], upper[0], upper[1]};
  return zone;
}

EffectiveZone EffectiveZone::polygon(std::vector<std::array<double, 2>> vertices) {
  if (vertices.size() < 3) {
    throw Error("effective zone: a polygon needs at least 3 vertices");
  }
  // A simple polygon: no edge of zero length, no two edges that meet but at their shared vertex
  // (a bow-tie's inside is ambiguous, and the crossing tests assume one outline).
  const std::size_t n = vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (vertices[i] == vertices[(i + 1) % n]) {
      throw Error("effective zone: the polygon's vertices " + std::to_string(i + 1) + " and " +
                  std::to_string((i + 1) % n + 1) + " coincide at " + pointText(vertices[i]));
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Point &a = vertices[i];
    const Point &b = vertices[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool next = j == i + 1;
      const bool previous = i == 0 && j == n - 1;
      const Point &c = vertices[j];
      const Point &d = vertices[(j + 1) % n];
      if (next || previous) {
        // Neighbours share a vertex: they may not fold back along each other.
        const Point &shared = next ? b : a;
        const Point &p = next ? a : b;
        const Point &q = next ? d : c;
        const bool foldsBack =
            orientation(p, shared, q) == 0.0 &&
            (p[0] - shared[0]) * (q[0] - shared[0]) + (p[1] - shared[1]) * (q[1] - shared[1]) > 0.0;
        if (foldsBack) {
          throw Error("effective zone: the polygon's edges " + std::to_string(i + 1) + " and " +
                      std::to_string(j + 1) + " fold back on each other at " + pointText(shared));
        }
        continue;
      }
      if (segmentsMeet(a, b, c, d)) {
        throw Error("effective zone: the polygon is not simple (its edges " + std::to_string(i + 1) +
                    ", from " + pointText(a) + ", and " + std::to_string(j + 1) + ", from " + pointText(c) +
                    ", cross or touch)");
      }
    }
  }
  EffectiveZone zone;
  zone.shape_ = Shape::polygon;
  zone.vertices_ = std::move(vertices);
  zone.bounds_ = {zone.vertices_[0][0], zone.vertices_[0][1], zone.vertices_[0][0], zone.vertices_[0][1]};
  for (const auto &v : zone.vertices_) {
    zone.bounds_ = {std::min(zone.bounds_[0], v[0]), std::min(zone.bounds_[1], v[1]),
                    std::max(zone.bounds_[2], v[0]), std::max(zone.bounds_[3], v[1])};
  }
  return zone;
}

bool EffectiveZone::contains(double x, double y) const {
  switch (shape_) {
  case Shape::everywhere:
    return true;
  case Shape::circle: {
    const double dx = x - center_[0], dy = y - center_[1];
    return dx * dx + dy * dy <= radius_ * radius_;
  }
  case Shape::rectangle:
    return x >= vertices_[0][0] && x <= vertices_[1][0] && y >= vertices_[0][1] && y <= vertices_[1][1];
  case Shape::polygon: {
    // Even-odd rule: count the edges a ray to +x crosses.
    bool inside = false;
    const std::size_t n = vertices_.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const auto &a = vertices_[i];
      const auto &b = vertices_[j];
      if ((a[1] > y) != (b[1] > y) && x < (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]) + a[0]) {
        inside = !inside;
      }
    }
    return inside;
  }
  }
  return false;
}

SegmentInZone EffectiveZone::clip(std::array<double, 2> a, std::array<double, 2> b) const {
  SegmentInZone out;
  if (shape_ == Shape::everywhere) {
    return out;
  }
  // A convex zone holds the whole segment between two of its points: most crack faces lie inside.
  const bool convex = shape_ == Shape::rectangle || shape_ == Shape::circle;
  if (convex && contains(a[0], a[1]) && contains(b[0], b[1])) {
    return out;
  }
  // Late in a run most crack faces lie away from the zone: a segment whose box is clear of the
  // shape's has no piece inside and crosses nothing. The shape's box is widened by 1e-9 of its
  // size, so that a segment the tests below would round onto the boundary is still tested.
  const double margin = 1e-9 * ((bounds_[2] - bounds_[0]) + (bounds_[3] - bounds_[1]));
  if (std::max(a[0], b[0]) < bounds_[0] - margin || std::max(a[1], b[1]) < bounds_[1] - margin ||
      std::min(a[0], b[0]) > bounds_[2] + margin || std::min(a[1], b[1]) > bounds_[3] + margin) {
    out.share = 0.0;
    return out;
  }
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const auto keep = [&](double t) {
    if (t > 0.0 && t < 1.0) {
      out.crossings.push_back(t);
    }
  };
  if (shape_ == Shape::circle) {
    // |a + t d - c|^2 = R^2
    const double fx = a[0] - center_[0], fy = a[1] - center_[1];
    const double qa = dx * dx + dy * dy;
    const double qb = 2.0 * (fx * dx + fy * dy);
    const double qc = fx * fx + fy * fy - radius_ * radius_;
    const double discriminant = qb * qb - 4.0 * qa * qc;
    if (qa > 0.0 && discriminant > 0.0) {
      const double root = std::sqrt(discriminant);
      keep((-qb - root) / (2.0 * qa));
      keep((-qb + root) / (2.0 * qa));
    }
  } else {
    const std::span<const std::array<double, 2>> corners =
        shape_ == Shape::rectangle ? std::span<const std::array<double, 2>>(rectangleCorners_)
                                   : std::span<const std::array<double, 2>>(vertices_);
    // a + t d = p + s e; each corner counted once (s in [0, 1)).
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const auto &p = corners[i];
      const auto &q = corners[(i + 1) % corners.size()];
      const double ex = q[0] - p[0], ey = q[1] - p[1];
      const double denominator = dx * ey - dy * ex;
      if (denominator == 0.0) {
        continue; // parallel: a segment along an edge crosses it at the adjacent edges
      }
      const double px = p[0] - a[0], py = p[1] - a[1];
      const double t = (px * ey - py * ex) / denominator;
      const double s = (px * dy - py * dx) / denominator;
      if (s >= 0.0 && s < 1.0) {
        keep(t);
      }
    }
  }
  std::sort(out.crossings.begin(), out.crossings.end());
  out.crossings.erase(std::unique(out.crossings.begin(), out.crossings.end()), out.crossings.end());
  double share = 0.0;
  double from = 0.0;
  for (std::size_t i = 0; i <= out.crossings.size(); ++i) {
    const double to = i < out.crossings.size() ? out.crossings[i] : 1.0;
    const double t = 0.5 * (from + to);
    if (to > from && contains(a[0] + t * dx, a[1] + t * dy)) {
      share += to - from;
    }
    from = to;
  }
  out.share = std::clamp(share, 0.0, 1.0);
  return out;
}

std::vector<std::array<double, 2>> crackEndGaps(const solid::CrackNetwork &cracks) {
  // By the pair's lower node id (dense): a node lies on one side of one crack, so its pair is one,
  // but at a branch of three or more sides, where the pairs that share a node are averaged.
  int nodes = 0;
  for (const auto &f : cracks.faces) {
    nodes = std::max({nodes, f.sideA[0] + 1, f.sideA[1] + 1, f.sideB[0] + 1, f.sideB[1] + 1});
  }
  std::vector<double> sum(static_cast<std::size_t>(nodes), 0.0);
  std::vector<int> count(static_cast<std::size_t>(nodes), 0);
  const auto key = [](const solid::CrackFace &f, std::size_t k) {
    return static_cast<std::size_t>(std::min(f.sideA[k], f.sideB[k]));
  };
  for (const auto &f : cracks.faces) {
    for (std::size_t k = 0; k < 2; ++k) {
      sum[key(f, k)] += std::max(f.opening[k], 0.0);
      ++count[key(f, k)];
    }
  }
  std::vector<std::array<double, 2>> gaps(cracks.faces.size());
  for (std::size_t i = 0; i < cracks.faces.size(); ++i) {
    for (std::size_t k = 0; k < 2; ++k) {
      const std::size_t at = key(cracks.faces[i], k);
      gaps[i][k] = sum[at] / count[at];
    }
  }
  return gaps;
}

void requireEndGaps(const solid::CrackNetwork &cracks, std::span<const std::array<double, 2>> gaps) {
  if (gaps.size() != cracks.faces.size()) {
    throw Error("coupling: " + std::to_string(gaps.size()) + " crack end gaps for " +
                std::to_string(cracks.faces.size()) + " crack faces");
  }
}

FaceInZone faceInZone(const EffectiveZone &zone, const solid::CrackFace &face, std::span<const double> x,
                      std::array<double, 2> endGaps) {
  const auto end = [&](int k) {
    const auto a = static_cast<std::size_t>(face.sideA[static_cast<std::size_t>(k)]);
    const auto b = static_cast<std::size_t>(face.sideB[static_cast<std::size_t>(k)]);
    return std::array<double, 2>{0.5 * (x[2 * a] + x[2 * b]), 0.5 * (x[2 * a + 1] + x[2 * b + 1])};
  };
  const auto p = end(0), q = end(1);
  FaceInZone out;
  out.middleX = 0.5 * (p[0] + q[0]);
  const auto clipped = zone.clip(p, q);
  out.share = clipped.share;
  if (clipped.crossings.empty()) {
    return out;
  }
  // Leaving from the inside end: the crossing nearest it (from the first end if both are inside
  // or both outside, where the gas's way along the face is not known).
  const bool fromSecond = !zone.contains(p[0], p[1]) && zone.contains(q[0], q[1]);
  const double t = fromSecond ? clipped.crossings.back() : clipped.crossings.front();
  out.crosses = true;
  out.edgeAperture = (1.0 - t) * endGaps[0] + t * endGaps[1];
  out.edgeX = p[0] + t * (q[0] - p[0]);
  return out;
}

double ventOpening(double outside, double ramp) {
  if (!(outside > 0.0)) {
    return 0.0;
  }
  return ramp > 0.0 ? std::min(outside / ramp, 1.0) : 1.0;
}

std::string EffectiveZone::describe() const {
  std::ostringstream out;
  switch (shape_) {
  case Shape::everywhere:
    out << "everywhere";
    break;
  case Shape::circle:
    out << "circle centre (" << center_[0] << ", " << center_[1] << ") m, radius " << radius_ << " m";
    break;
  case Shape::rectangle:
    out << "rectangle [" << vertices_[0][0] << ", " << vertices_[1][0] << "] x [" << vertices_[0][1] << ", "
        << vertices_[1][1] << "] m";
    break;
  case Shape::polygon:
    out << "polygon of " << vertices_.size() << " vertices";
    break;
  }
  return out.str();
}

} // namespace blast::coupling
