#include "blast/coupling/EffectiveZone.h"

#include "blast/core/Error.h"

#include <cmath>
#include <sstream>

namespace blast::coupling {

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
  return zone;
}

EffectiveZone EffectiveZone::rectangle(std::array<double, 2> lower, std::array<double, 2> upper) {
  if (!(upper[0] > lower[0] && upper[1] > lower[1])) {
    throw Error("effective zone: the upper corner must lie above and right of the lower one");
  }
  EffectiveZone zone;
  zone.shape_ = Shape::rectangle;
  zone.vertices_ = {lower, upper};
  return zone;
}

EffectiveZone EffectiveZone::polygon(std::vector<std::array<double, 2>> vertices) {
  if (vertices.size() < 3) {
    throw Error("effective zone: a polygon needs at least 3 vertices");
  }
  EffectiveZone zone;
  zone.shape_ = Shape::polygon;
  zone.vertices_ = std::move(vertices);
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
