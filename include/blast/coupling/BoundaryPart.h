#pragma once
// A part of a chamber's boundary cut off by planes normal to an axis (min <= x_axis <= max): a
// borehole holding an explosive column and an air gap above it is one slot of the solid but two
// chambers of the gas, the column's up to the column's top and the gap's above it. The cut is
// exact: a face that crosses a plane is shared at the crossing, and the chamber is closed by the
// chord along the plane.
#include <limits>

namespace blast::coupling {

struct BoundaryPart {
  int axis = -1; // 0: x (r), 1: y (z); -1: the whole boundary
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();

  [[nodiscard]] bool whole() const { return axis < 0; }
  [[nodiscard]] bool contains(double x, double y) const {
    if (axis < 0) {
      return true;
    }
    const double c = axis == 0 ? x : y;
    return c >= min && c <= max;
  }
};

// The detonation front running along an explosive column: the products load the chamber's walls
// only where the front has passed (the explosive ahead of it is still solid). The front starts at
// `from` at `time` and runs towards `to` at `velocity` (the VOD).
struct DetonationFront {
  int axis = -1;               // 0: x (r), 1: y (z); -1: no front, the whole part is loaded
  double from = 0.0, to = 0.0; // m
  double velocity = 0.0;       // m/s
  double time = 0.0;           // s

  // Whether the front has reached coordinate c (along the axis) at time t.
  [[nodiscard]] bool reached(double c, double t) const {
    if (axis < 0) {
      return true;
    }
    const double run = velocity * (t - time);
    return to >= from ? c <= from + run : c >= from - run;
  }
};

} // namespace blast::coupling
