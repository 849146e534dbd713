#pragma once
// The outlines the benchmarks time, generated in memory as part JSON text
// with the same recipes as scripts/generate_parts.py: a polygonal ellipse
// with exact decimal coordinates (nearly convex: most vertices are on the
// hull) and a random star-shaped polygon with integer coordinates
// (non-convex, a small hull).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace partfeed::bench {

using Integer_point = std::pair<std::int64_t, std::int64_t>;

constexpr double outline_pi = 3.14159265358979323846;

struct Outline {
  std::string shape;
  std::size_t size = 0;
  std::string json;
};

// Consecutive vertices turning strictly counter-clockwise about the origin,
// winding once, make a simple polygon; rounding must not have broken that.
inline void check_star_shaped(const std::vector<Integer_point>& points, const std::string& what) {
  double turned = 0;
  for (std::size_t k = 0, n = points.size(); k < n; ++k) {
    const auto [x0, y0] = points[k];
    const auto [x1, y1] = points[(k + 1) % n];
    const std::int64_t cross = x0 * y1 - y0 * x1;
    if (cross <= 0) throw std::logic_error(what + ": rounding broke the angular order at vertex " + std::to_string(k));
    turned += std::atan2(static_cast<double>(cross), static_cast<double>(x0 * x1 + y0 * y1));
  }
  if (std::abs(turned - 2 * outline_pi) > 1e-6) throw std::logic_error(what + ": the outline does not wind once");
}

// "-123.456" from -123456 with three decimals.
inline void append_decimal(std::string& out, std::int64_t scaled, int decimals) {
  if (scaled < 0) out += '-';
  const std::uint64_t magnitude = static_cast<std::uint64_t>(scaled < 0 ? -scaled : scaled);
  std::uint64_t unit = 1;
  for (int i = 0; i < decimals; ++i) unit *= 10;
  out += std::to_string(magnitude / unit);
  if (decimals == 0) return;
  std::string fraction = std::to_string(magnitude % unit);
  out += '.';
  out.append(static_cast<std::size_t>(decimals) - fraction.size(), '0');
  out += fraction;
}

inline std::string part_json(const std::string& name, const std::vector<Integer_point>& points, int decimals) {
  std::string json = "{\n  \"name\": \"" + name + "\",\n  \"units\": \"mm\",\n  \"vertices\": [\n";
  json.reserve(json.size() + points.size() * 32);
  for (std::size_t k = 0; k < points.size(); ++k) {
    json += "    [";
    append_decimal(json, points[k].first, decimals);
    json += ", ";
    append_decimal(json, points[k].second, decimals);
    json += k + 1 < points.size() ? "],\n" : "]\n";
  }
  json += "  ]\n}\n";
  return json;
}

// Semi-axes 1000 and 600 (mm) with three decimals, written as JSON numbers
// such as 999.980, which the reader takes exactly.
inline Outline ellipse(std::size_t n) {
  constexpr int decimals = 3;
  constexpr double a = 1000e3, b = 600e3;  // in units of 10^-3
  std::vector<Integer_point> points;
  points.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = 2 * outline_pi * static_cast<double>(k) / static_cast<double>(n);
    points.emplace_back(std::llround(a * std::cos(t)), std::llround(b * std::sin(t)));
  }
  const std::string name = "ellipse_" + std::to_string(n);
  check_star_shaped(points, name);
  return {"ellipse", n, part_json(name, points, decimals)};
}

// One angle per sector, jittered; radii uniform in [R/2, R]; integer
// coordinates. A fixed seed makes every run time the same outlines.
inline Outline star(std::size_t n) {
  constexpr double radius = 1e8;
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double sector = 2 * outline_pi / static_cast<double>(n);
  std::vector<Integer_point> points;
  points.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double angle = sector * (static_cast<double>(k) + 0.9 * unit(random));
    const double r = radius * (0.5 + 0.5 * unit(random));
    points.emplace_back(std::llround(r * std::cos(angle)), std::llround(r * std::sin(angle)));
  }
  const std::string name = "star_" + std::to_string(n);
  check_star_shaped(points, name);
  return {"star", n, part_json(name, points, 0)};
}

}  // namespace partfeed::bench
