#include "partfeed/part.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/outline_checks.h"
#include "partfeed/errors.h"

namespace partfeed {

namespace {

std::size_t bit_length(const Rational& q) {
  return mpz_sizeinbase(q.get_num_mpz_t(), 2) + mpz_sizeinbase(q.get_den_mpz_t(), 2);
}

void check_limits(const std::vector<Rational_point>& outline, const Part_limits& limits, const char* what) {
  if (outline.size() > limits.max_vertices)
    throw Limit_exceeded("the outline has " + std::to_string(outline.size()) + " vertices; the limit is " +
                         std::to_string(limits.max_vertices));
  for (std::size_t i = 0; i < outline.size(); ++i)
    for (const Rational* c : {&outline[i].x, &outline[i].y})
      if (bit_length(*c) > limits.max_coordinate_bits)
        throw Limit_exceeded(std::string(what) + (outline.size() > 1 ? " " + std::to_string(i) : std::string()) +
                             " has a coordinate of " + std::to_string(bit_length(*c)) + " bits; the limit is " +
                             std::to_string(limits.max_coordinate_bits));
}

// Twice the signed area and the centroid's moment sums (shoelace formula).
// With integer coordinates (scaled by the common denominator) the sums run in
// integers, which is far cheaper than rationals for large outlines.
template <typename Number>
struct Moments {
  Number twice_area = 0, sum_x = 0, sum_y = 0;

  void add(const Number& ax, const Number& ay, const Number& bx, const Number& by) {
    const Number cross = ax * by - bx * ay;
    twice_area += cross;
    sum_x += (ax + bx) * cross;
    sum_y += (ay + by) * cross;
  }
};

struct Area_and_centroid {
  Rational twice_area;
  Rational_point centroid;
};

Area_and_centroid area_and_centroid(const std::vector<Rational_point>& v, const Rational& scale) {
  const std::size_t n = v.size();
  const bool integral = std::all_of(v.begin(), v.end(), [&](const Rational_point& p) {
    return Rational(p.x * scale).get_den() == 1 && Rational(p.y * scale).get_den() == 1;
  });
  if (integral) {
    std::vector<mpz_class> x(n), y(n);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = Rational(v[i].x * scale).get_num();
      y[i] = Rational(v[i].y * scale).get_num();
    }
    Moments<mpz_class> m;
    for (std::size_t i = 0; i < n; ++i) m.add(x[i], y[i], x[(i + 1) % n], y[(i + 1) % n]);
    // Scaled by s: area by s^2, moments by s^3, centroid by s.
    const Rational twice_area = Rational(m.twice_area) / (scale * scale);
    const Rational denominator = 3 * Rational(m.twice_area) * scale;
    return {twice_area, {Rational(m.sum_x) / denominator, Rational(m.sum_y) / denominator}};
  }
  Moments<Rational> m;
  for (std::size_t i = 0; i < n; ++i) m.add(v[i].x, v[i].y, v[(i + 1) % n].x, v[(i + 1) % n].y);
  const Rational denominator = 3 * m.twice_area;
  return {m.twice_area, {m.sum_x / denominator, m.sum_y / denominator}};
}

}  // namespace

Part::Part(std::vector<Rational_point> outline, std::optional<Rational_point> center_of_mass, std::string name,
           const Part_limits& limits)
    : name_(std::move(name)) {
  check_limits(outline, limits, "vertex");
  if (center_of_mass) check_limits({*center_of_mass}, limits, "the center of mass");
  for (auto& p : outline) {
    p.x.canonicalize();
    p.y.canonicalize();
  }

  const Checked_outline checked = check_outline(outline);
  input_was_clockwise_ = checked.input_was_clockwise;
  removed_vertex_count_ = outline.size() - checked.vertices.size();
  vertices_.reserve(checked.vertices.size());
  for (std::size_t i : checked.vertices) vertices_.push_back(outline[i]);
  input_indices_ = checked.vertices;
  hull_.reserve(checked.hull.size());
  for (std::size_t i : checked.hull) hull_.push_back(outline[i]);

  const Area_and_centroid moments = area_and_centroid(vertices_, checked.scale);
  // A simple outline without straight-on vertices or spikes always encloses
  // area; this guards the division below all the same.
  if (sgn(moments.twice_area) <= 0) throw Invalid_part("the outline has zero area");
  area_ = moments.twice_area / 2;
  area_centroid_ = moments.centroid;

  center_of_mass_given_ = center_of_mass.has_value();
  center_of_mass_ = center_of_mass_given_ ? *center_of_mass : area_centroid_;
  center_of_mass_.x.canonicalize();
  center_of_mass_.y.canonicalize();
  check_center_of_mass(outline, checked, center_of_mass_, center_of_mass_given_);
}

namespace {

// About log2 |q| (within one), for q != 0.
long binary_exponent(const Rational& q) {
  return static_cast<long>(mpz_sizeinbase(q.get_num_mpz_t(), 2)) - static_cast<long>(mpz_sizeinbase(q.get_den_mpz_t(), 2));
}

}  // namespace

double Part::diameter() const {
  // Rotating calipers over the hull, in doubles: the value scales drawings and
  // sets size-relative thresholds (trap design's tie resolution and its
  // proportion limit), never an exact decision.
  // The coordinates are first divided by a power of two (exactly) that brings
  // the largest near 1, so that their squares stay finite and normal at any
  // scale (coordinates beyond a double's range included); the result is
  // scaled back, and is infinite only where the diameter itself is.
  const std::size_t n = hull_.size();
  long exponent = std::numeric_limits<long>::min();
  for (const Rational_point& p : hull_)
    for (const Rational* q : {&p.x, &p.y})
      if (sgn(*q) != 0) exponent = std::max(exponent, binary_exponent(*q));
  if (exponent == std::numeric_limits<long>::min()) return 0;  // (no hull has all its vertices at the origin)
  std::vector<double> x(n), y(n);
  Rational scaled;
  const auto to_scaled_double = [&](const Rational& q) {
    if (exponent >= 0)
      mpq_div_2exp(scaled.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(exponent));
    else
      mpq_mul_2exp(scaled.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(-exponent));
    return scaled.get_d();
  };
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = to_scaled_double(hull_[i].x);
    y[i] = to_scaled_double(hull_[i].y);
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
  return std::ldexp(std::sqrt(best), static_cast<int>(std::clamp(exponent, -100000L, 100000L)));
}

}  // namespace partfeed
