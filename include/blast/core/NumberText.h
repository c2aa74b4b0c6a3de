#pragma once
// A number as a message shows it: six significant digits in the shorter of fixed and exponent
// form (std::to_string's fixed form shows 1e-9 as 0.000000 and 1e300 with 300 digits).
#include <cstdio>
#include <string>

namespace blast {

inline std::string numberText(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

} // namespace blast
