#include "partfeed/part.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/outline_checks.h"
#include "partfeed/convex_hull.h"
#include "partfeed/errors.h"

namespace partfeed {

namespace {

std::string point_text(const Rational_point& p) { return "(" + p.x.get_str() + ", " + p.y.get_str() + ")"; }

std::size_t bit_length(const Rational& q) {
  return mpz_sizeinbase(q.get_num_mpz_t(), 2) + mpz_sizeinbase(q.get_den_mpz_t(), 2);
}

void check_limits(const std::vector<Rational_point>& outline, const Part_limits& limits) {
  if (outline.size() > limits.max_vertices)
    throw Limit_exceeded("the outline has " + std::to_string(outline.size()) + " vertices; the limit is " +
                         std::to_string(limits.max_vertices));
  for (std::size_t i = 0; i < outline.size(); ++i)
    for (const Rational* c : {&outline[i].x, &outline[i].y})
      if (bit_length(*c) > limits.max_coordinate_bits)
        throw Limit_exceeded("vertex " + std::to_string(i) + " has a coordinate of " + std::to_string(bit_length(*c)) +
                             " bits; the limit is " + std::to_string(limits.max_coordinate_bits));
}

Rational twice_signed_area(const std::vector<Rational_point>& v) {
  Rational sum = 0;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const auto& a = v[i];
    const auto& b = v[(i + 1) % n];
    sum += a.x * b.y - b.x * a.y;
  }
  return sum;
}

Rational_point area_centroid_of(const std::vector<Rational_point>& v, const Rational& twice_area) {
  Rational sx = 0, sy = 0;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const auto& a = v[i];
    const auto& b = v[(i + 1) % n];
    const Rational cross = a.x * b.y - b.x * a.y;
    sx += (a.x + b.x) * cross;
    sy += (a.y + b.y) * cross;
  }
  const Rational denominator = 3 * twice_area;  // 6 * area
  return {sx / denominator, sy / denominator};
}

void check_center_of_mass(const std::vector<Rational_point>& hull, const std::vector<Rational_point>& vertices,
                          const std::vector<std::size_t>& input_indices, const Rational_point& com, bool given) {
  const Hull_location location = locate_in_convex(hull, com);
  if (location.kind == Hull_location::Kind::inside) return;
  const std::string what = given ? "the center of mass " : "the area centroid ";
  for (std::size_t i = 0; i < vertices.size(); ++i)
    if (vertices[i] == com)
      throw Invalid_part(what + point_text(com) + " lies exactly on vertex " + std::to_string(input_indices[i]) +
                         "; it must lie strictly inside the convex hull");
  if (location.kind == Hull_location::Kind::on_boundary) {
    const std::size_t i = location.edge;
    throw Invalid_part(what + point_text(com) + " lies on the boundary of the convex hull (hull edge from " +
                       point_text(hull[i]) + " to " + point_text(hull[(i + 1) % hull.size()]) +
                       "); it must lie strictly inside");
  }
  throw Invalid_part(what + point_text(com) + " lies outside the convex hull of the outline");
}

}  // namespace

Part::Part(std::vector<Rational_point> outline, std::optional<Rational_point> center_of_mass, std::string name,
           const Part_limits& limits)
    : name_(std::move(name)) {
  check_limits(outline, limits);
  if (center_of_mass) check_limits({*center_of_mass}, limits);

  Cleaned_outline cleaned = clean_outline(outline);
  removed_vertex_count_ = outline.size() - cleaned.vertices.size();
  check_simple(cleaned);

  Rational twice_area = twice_signed_area(cleaned.vertices);
  if (sgn(twice_area) == 0) throw Invalid_part("the outline has zero area");
  if (sgn(twice_area) < 0) {
    input_was_clockwise_ = true;
    std::reverse(cleaned.vertices.begin(), cleaned.vertices.end());
    std::reverse(cleaned.input_indices.begin(), cleaned.input_indices.end());
    twice_area = -twice_area;
  }
  vertices_ = std::move(cleaned.vertices);
  input_indices_ = std::move(cleaned.input_indices);
  area_ = twice_area / 2;
  area_centroid_ = area_centroid_of(vertices_, twice_area);
  hull_ = convex_hull(vertices_);

  center_of_mass_given_ = center_of_mass.has_value();
  center_of_mass_ = center_of_mass_given_ ? *center_of_mass : area_centroid_;
  check_center_of_mass(hull_, vertices_, input_indices_, center_of_mass_, center_of_mass_given_);
}

double Part::diameter() const {
  // Rotating calipers over the hull, in doubles: the value only scales drawings.
  const std::size_t n = hull_.size();
  std::vector<double> x(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = hull_[i].x.get_d();
    y[i] = hull_[i].y.get_d();
  }
  auto dist2 = [&](std::size_t a, std::size_t b) { return (x[a] - x[b]) * (x[a] - x[b]) + (y[a] - y[b]) * (y[a] - y[b]); };
  auto area2 = [&](std::size_t a, std::size_t b, std::size_t c) {
    return std::abs((x[b] - x[a]) * (y[c] - y[a]) - (y[b] - y[a]) * (x[c] - x[a]));
  };
  double best = 0;
  for (std::size_t i = 0, j = 1; i < n; ++i) {
    const std::size_t next = (i + 1) % n;
    while (area2(i, next, (j + 1) % n) > area2(i, next, j)) j = (j + 1) % n;
    best = std::max({best, dist2(i, j), dist2(next, j)});
  }
  return std::sqrt(best);
}

}  // namespace partfeed
