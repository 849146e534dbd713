#pragma once
// Reported figures: decimals rounded for people and for JSON.

#include <algorithm>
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

// `value` with `digits` decimal places, as text. In exponent form from 10^15
// up (10 significant digits: fixed point would print digits that a double
// does not hold) and below 10^-6 (the significant digits those places give).
inline std::string decimal(double value, int digits) {
  const double r = rounded(value, digits);
  const double size = std::fabs(r);
  int significant = 0;  // 0: fixed point
  if (size >= 1e15) significant = 10;
  if (size > 0 && size < 1e-6) significant = std::max(1, digits + static_cast<int>(std::floor(std::log10(size))) + 1);
  const auto print = [&](char* to, std::size_t room) {
    return significant > 0 ? std::snprintf(to, room, "%.*e", significant - 1, r) : std::snprintf(to, room, "%.*f", digits, r);
  };
  std::string text(static_cast<std::size_t>(print(nullptr, 0)) + 1, '\0');
  text.resize(static_cast<std::size_t>(print(text.data(), text.size())));
  return text;
}

// An angle in [0, 360) degrees rounded to `digits` decimal places: one that
// rounds up to 360 is 0.
inline double rounded_turn(double degrees, int digits) {
  const double r = rounded(degrees, digits);
  return r >= 360 ? 0.0 : r;
}

}  // namespace partfeed
