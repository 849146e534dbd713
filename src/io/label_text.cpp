#include "io/label_text.h"

#include <algorithm>
#include <cmath>

#include "io/number_format.h"

namespace partfeed {
namespace io {

std::string length_text(double value) {
  const double magnitude = std::abs(value);
  const int digits = magnitude > 0 ? std::clamp(3 - static_cast<int>(std::floor(std::log10(magnitude))), 0, 6) : 0;
  std::string s = decimal(value, digits);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

std::string degrees_text(double value) { return decimal(value, 1) + "\u00b0"; }

}  // namespace io
}  // namespace partfeed
