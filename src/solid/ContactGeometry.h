#pragma once
// Geometry shared by the contact's broad phase (ContactSearch.cpp) and its narrow phase
// (ContactModel.cpp); private to the solid library.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

namespace blast::solid::contact {

// Depth (of the face length) beyond which a pair coming into contact is taken as hidden until now,
// not as a penetration made in one step: see Candidate::initialDepth.
inline constexpr double hiddenDepthRatio = 0.002;

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

inline Vec2 at(std::span<const double> values, int node) {
  const auto i = 2 * static_cast<std::size_t>(node);
  return {values[i], values[i + 1]};
}

inline double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}

// The distance within which a node may reach face [a, b] before the next search, when the two may
// move `reach` (m) towards each other and the face grow by as much: contact needs a distance of at
// most `ratio` x the face's length (ContactParameters::maxPenetrationRatio).
inline double searchRadius(Vec2 a, Vec2 b, double reach, double ratio) {
  const double length = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y));
  return reach + ratio * (length + reach);
}

// Squared distance from p to the segment [a, b].
inline double squaredDistanceToSegment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d{b.x - a.x, b.y - a.y};
  const Vec2 ap{p.x - a.x, p.y - a.y};
  const double lengthSquared = dot(d, d);
  const double s = lengthSquared > 0.0 ? std::clamp(dot(ap, d) / lengthSquared, 0.0, 1.0) : 0.0;
  const Vec2 r{ap.x - s * d.x, ap.y - s * d.y};
  return dot(r, r);
}

} // namespace blast::solid::contact
