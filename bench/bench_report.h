#pragma once
// What every benchmark's Markdown table shares: time cells, sizes, and the
// growth exponent fitted to them.

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace partfeed::bench {

// Milliseconds with three significant digits or so ("0.123", "12.3", "123");
// "–" for NaN (not measured).
inline std::string milliseconds(double seconds) {
  if (std::isnan(seconds)) return "–";
  const double ms = seconds * 1e3;
  char text[32];
  std::snprintf(text, sizeof(text), ms >= 100 ? "%.0f" : ms >= 10 ? "%.1f" : ms >= 1 ? "%.2f" : "%.3f", ms);
  return text;
}

// A fixed number of decimals; "–" for NaN.
inline std::string fixed(double value, int decimals) {
  if (std::isnan(value)) return "–";
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

// "10^3" for powers of ten, the number otherwise.
inline std::string power_of_ten(std::size_t n) {
  int e = 0;
  std::size_t m = n;
  while (m >= 10 && m % 10 == 0) {
    m /= 10;
    ++e;
  }
  return m == 1 && e > 0 ? "10^" + std::to_string(e) : std::to_string(n);
}

// Least-squares slope of log(y) against log(x): y ~ x^slope. NaN with fewer
// than two points.
inline double growth_exponent(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() < 2) return NAN;
  Eigen::MatrixXd design(static_cast<Eigen::Index>(x.size()), 2);
  Eigen::VectorXd log_y(static_cast<Eigen::Index>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    design(row, 0) = std::log(x[i]);
    design(row, 1) = 1.0;
    log_y(row) = std::log(std::max(y[i], 1e-9));
  }
  const Eigen::Vector2d fit = design.colPivHouseholderQr().solve(log_y);
  return fit(0);
}

}  // namespace partfeed::bench
