#pragma once
// Reported figures: decimals rounded for people and for JSON.

#include <cmath>
#include <cstdio>
#include <string>

namespace partfeed {

// `value` rounded to `digits` decimal places, as a double (for JSON).
inline double rounded(double value, int digits) {
  const double scale = std::pow(10.0, digits);
  const double r = std::round(value * scale) / scale;
  return r == 0 ? 0.0 : r;  // no "-0"
}

// `value` with `digits` decimal places, as text.
inline std::string decimal(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, rounded(value, digits));
  return buffer;
}

}  // namespace partfeed
