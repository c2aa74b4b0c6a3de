#pragma once
// The effective zone of the paper (Section 1 and Fig. 19): the region around a borehole within
// which the detonation gas loads the faces it reaches. A crack that leaves the zone lets its gas
// escape to the atmosphere. The paper leaves its size open ("further study is required"); it is a
// plain model value here, so that a calibration can fit it.
#include <array>
#include <string>
#include <vector>

namespace blast::coupling {

class EffectiveZone {
public:
  enum class Shape { everywhere, circle, rectangle, polygon };

  static EffectiveZone everywhere();
  static EffectiveZone circle(std::array<double, 2> center, double radius);
  static EffectiveZone rectangle(std::array<double, 2> lower, std::array<double, 2> upper);
  // A simple polygon (either orientation), at least 3 vertices.
  static EffectiveZone polygon(std::vector<std::array<double, 2>> vertices);

  [[nodiscard]] bool contains(double x, double y) const;
  [[nodiscard]] Shape shape() const { return shape_; }
  [[nodiscard]] std::string describe() const;

private:
  Shape shape_ = Shape::everywhere;
  std::array<double, 2> center_{};
  double radius_ = 0.0;
  std::vector<std::array<double, 2>> vertices_; // polygon, or the rectangle's two corners
};

} // namespace blast::coupling
