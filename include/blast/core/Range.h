#pragma once
// An interval of allowed values for an input, open or closed at either end.
#include <limits>
#include <string>

namespace blast {

struct Range {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lowerOpen = true;
  bool upperOpen = true;

  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, true}; }
  static Range nonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }
  static Range openClosed(double lo, double hi) { return {lo, hi, true, false}; } // (lo, hi]
  static Range atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, true}; }
  static Range above(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, true}; }

  [[nodiscard]] bool contains(double v) const;
  // "(0, inf)", "[1, 2]", ...
  [[nodiscard]] std::string describe() const;
};

} // namespace blast
