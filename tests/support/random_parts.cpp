#include "support/random_parts.h"

#include <gmpxx.h>

#include <algorithm>
#include <cassert>
#include <limits>
#include <stdexcept>
#include <utility>

namespace partfeed::test {

// ---- Random numbers -----------------------------------------------------------

std::uint64_t uniform_below(Rng& rng, std::uint64_t n) {
  if (n == 0) throw std::invalid_argument("uniform_below: n must be positive");
  // 2^64 mod n: draws below it would bias the remainder.
  const std::uint64_t threshold = (0 - n) % n;
  for (;;) {
    const std::uint64_t x = rng();
    if (x >= threshold) return x % n;
  }
}

std::int64_t uniform_int(Rng& rng, std::int64_t lo, std::int64_t hi) {
  if (lo > hi) throw std::invalid_argument("uniform_int: empty range");
  const std::uint64_t span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
  const std::uint64_t offset = span == std::numeric_limits<std::uint64_t>::max() ? rng() : uniform_below(rng, span + 1);
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + offset);
}

double uniform_unit(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

bool bernoulli(Rng& rng, std::uint64_t numerator, std::uint64_t denominator) {
  return uniform_below(rng, denominator) < numerator;
}

// ---- Exact geometry ---------------------------------------------------------------

Rational ratio(std::int64_t numerator, std::int64_t denominator) {
  if (denominator == 0) throw std::invalid_argument("ratio: zero denominator");
  Rational r(numerator, denominator);
  r.canonicalize();
  return r;
}

Rational orientation(const Rational_point& a, const Rational_point& b, const Rational_point& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

namespace {

// 0 for angles in [0, 180), 1 for [180, 360).
int half_of(const Rational_point& v) { return (sgn(v.y) > 0 || (sgn(v.y) == 0 && sgn(v.x) > 0)) ? 0 : 1; }

Rational_point operator+(const Rational_point& a, const Rational_point& b) { return {a.x + b.x, a.y + b.y}; }

Rational_point scaled(const Rational& s, const Rational_point& p) { return {s * p.x, s * p.y}; }

Rational_point rounded(const Rational_point& p) { return {round_to_integer(p.x), round_to_integer(p.y)}; }

// Drops repeated consecutive vertices and vertices where the outline goes
// straight on, so that generated outlines are already clean.
std::vector<Rational_point> without_collinear(std::vector<Rational_point> outline) {
  bool changed = true;
  while (changed && outline.size() >= 3) {
    changed = false;
    const std::size_t n = outline.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Rational_point& prev = outline[(i + n - 1) % n];
      const Rational_point& next = outline[(i + 1) % n];
      if (outline[i] == prev || sgn(orientation(prev, outline[i], next)) == 0) {
        outline.erase(outline.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
    }
  }
  return outline;
}

}  // namespace

int compare_angles(const Rational_point& a, const Rational_point& b) {
  const int ha = half_of(a);
  const int hb = half_of(b);
  if (ha != hb) return ha < hb ? -1 : 1;
  const int cross = sgn(a.x * b.y - a.y * b.x);
  return -cross;
}

std::vector<Rational_point> simple_convex_hull(std::vector<Rational_point> points) {
  std::sort(points.begin(), points.end(), [](const Rational_point& a, const Rational_point& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() <= 1) return points;
  std::vector<Rational_point> hull;
  // Lower chain left to right, then upper chain right to left; a point is
  // kept only where the chain turns strictly left.
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = hull.size();
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Rational_point& p = pass == 0 ? points[k] : points[points.size() - 1 - k];
      while (hull.size() >= start + 2 && sgn(orientation(hull[hull.size() - 2], hull.back(), p)) <= 0) hull.pop_back();
      hull.push_back(p);
    }
    hull.pop_back();  // the last point starts the other chain
  }
  if (hull.size() == 2 && hull[0] == hull[1]) hull.pop_back();
  // Start from the lowest, then leftmost, point.
  const auto lowest = std::min_element(hull.begin(), hull.end(), [](const Rational_point& a, const Rational_point& b) {
    return a.y < b.y || (a.y == b.y && a.x < b.x);
  });
  std::rotate(hull.begin(), lowest, hull.end());
  return hull;
}

Rational twice_signed_area(const std::vector<Rational_point>& outline) {
  Rational sum = 0;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Rational_point& a = outline[i];
    const Rational_point& b = outline[(i + 1) % outline.size()];
    sum += a.x * b.y - a.y * b.x;
  }
  return sum;
}

Rational_point unit_circle_point(Rng& rng, int quadrant, std::uint32_t q) {
  const mpz_class qq = q;
  const mpz_class p = static_cast<unsigned long>(uniform_below(rng, q));
  const mpz_class denominator = qq * qq + p * p;
  Rational c(mpz_class(qq * qq - p * p), denominator);
  Rational s(mpz_class(2 * p * qq), denominator);
  c.canonicalize();
  s.canonicalize();
  switch (quadrant & 3) {
    case 0:
      return {c, s};
    case 1:
      return {-s, c};
    case 2:
      return {-c, -s};
    default:
      return {s, -c};
  }
}

Rational_point random_unit_circle_point(Rng& rng, std::uint32_t q) {
  const int quadrant = static_cast<int>(uniform_below(rng, 4));
  return unit_circle_point(rng, quadrant, q);
}

Rational_point rotate(const Rational_point& p, const Rational_point& unit) {
  return {p.x * unit.x - p.y * unit.y, p.x * unit.y + p.y * unit.x};
}

Rational round_to_integer(const Rational& value) {
  // floor(|v| + 1/2) with the sign of v.
  const Rational magnitude = abs(value) + Rational(1, 2);
  mpz_class floor_value;
  mpz_fdiv_q(floor_value.get_mpz_t(), magnitude.get_num_mpz_t(), magnitude.get_den_mpz_t());
  return sgn(value) < 0 ? Rational(-floor_value) : Rational(floor_value);
}

// ---- Parts -----------------------------------------------------------------------

std::vector<Rational_point> random_convex_polygon(Rng& rng, std::size_t max_vertices, Grid grid,
                                                  std::int64_t scale) {
  if (max_vertices < 3) throw std::invalid_argument("random_convex_polygon: max_vertices < 3");
  const std::uint32_t q = grid == Grid::integer ? (1u << 16) : (1u << 12);
  for (;;) {
    const auto n = static_cast<std::size_t>(uniform_int(rng, 3, static_cast<std::int64_t>(max_vertices)));
    const bool on_ellipse = bernoulli(rng, 1, 2);
    const Rational a = uniform_int(rng, std::max<std::int64_t>(1, scale / 5), scale);
    const Rational b = uniform_int(rng, std::max<std::int64_t>(1, scale / 5), scale);
    const Rational_point rotation = random_unit_circle_point(rng, 64);
    const Rational_point offset{Rational(uniform_int(rng, -scale, scale)), Rational(uniform_int(rng, -scale, scale))};
    std::vector<Rational_point> points;
    for (std::size_t i = 0; i < n; ++i) {
      const Rational_point u = random_unit_circle_point(rng, q);
      Rational_point p;
      if (on_ellipse) {
        p = {a * u.x, b * u.y};
      } else {
        const Rational radius = uniform_int(rng, std::max<std::int64_t>(1, scale / 4), scale);
        p = scaled(radius, u);
      }
      p = rotate(p, rotation) + offset;
      points.push_back(grid == Grid::integer ? rounded(p) : p);
    }
    std::vector<Rational_point> hull = simple_convex_hull(points);
    if (hull.size() >= 3) return hull;
  }
}

std::vector<Rational_point> random_star_polygon(Rng& rng, std::size_t vertices, Grid grid, std::int64_t scale) {
  if (vertices < 4) throw std::invalid_argument("random_star_polygon: fewer than 4 vertices");
  const std::uint32_t q = grid == Grid::integer ? (1u << 16) : (1u << 10);
  const auto angle_less = [](const Rational_point& a, const Rational_point& b) { return compare_angles(a, b) < 0; };
  for (;;) {
    // At least one direction per quadrant keeps every angular gap below 180
    // degrees, so the origin is strictly inside the kernel.
    std::vector<Rational_point> directions;
    for (std::size_t i = 0; i < vertices; ++i) {
      const int quadrant = i < 4 ? static_cast<int>(i) : static_cast<int>(uniform_below(rng, 4));
      directions.push_back(unit_circle_point(rng, quadrant, q));
    }
    std::sort(directions.begin(), directions.end(), angle_less);
    bool distinct = true;
    for (std::size_t i = 0; i + 1 < directions.size(); ++i)
      if (compare_angles(directions[i], directions[i + 1]) == 0) distinct = false;
    if (!distinct) continue;
    std::vector<Rational_point> outline;
    for (const Rational_point& u : directions) {
      const Rational radius = uniform_int(rng, std::max<std::int64_t>(1, scale / 10), scale);
      const Rational_point p = scaled(radius, u);
      outline.push_back(grid == Grid::integer ? rounded(p) : p);
    }
    // Rounding may reorder nearly equal directions: keep the outline only if
    // it still turns strictly counter-clockwise about the origin, once.
    bool star = true;
    const Rational_point origin{0, 0};
    for (std::size_t i = 0; i < outline.size(); ++i) {
      const Rational_point& p = outline[i];
      const Rational_point& next = outline[(i + 1) % outline.size()];
      if (sgn(orientation(origin, p, next)) <= 0) star = false;
      if (i + 1 < outline.size() && compare_angles(p, next) >= 0) star = false;
    }
    if (!star) continue;
    outline = without_collinear(outline);
    if (outline.size() >= 3) return outline;
  }
}

std::vector<Rational_point> random_comb_polygon(Rng& rng, std::size_t max_teeth) {
  if (max_teeth < 2) throw std::invalid_argument("random_comb_polygon: max_teeth < 2");
  const auto teeth = static_cast<std::size_t>(uniform_int(rng, 2, static_cast<std::int64_t>(max_teeth)));
  const std::int64_t max_gap = bernoulli(rng, 1, 2) ? 300 : 1000;
  std::vector<std::int64_t> left(teeth), right(teeth), height(teeth);
  const std::int64_t base = uniform_int(rng, 20, 1000);
  std::int64_t x = 0;
  for (std::size_t i = 0; i < teeth; ++i) {
    if (i > 0) x += uniform_int(rng, 1, max_gap);
    left[i] = x;
    x += uniform_int(rng, 1, 1000);
    right[i] = x;
    height[i] = base + uniform_int(rng, 200, 5000);
  }
  const std::int64_t width = x;
  std::vector<Rational_point> outline;
  const auto add = [&outline](std::int64_t px, std::int64_t py) { outline.push_back({Rational(px), Rational(py)}); };
  if (bernoulli(rng, 1, 3)) {  // a fork: a handle below the base
    const std::int64_t handle_left = uniform_int(rng, 0, width - 1);
    const std::int64_t handle_right = uniform_int(rng, handle_left + 1, width);
    const std::int64_t length = uniform_int(rng, 200, 5000);
    add(0, 0);
    add(handle_left, 0);
    add(handle_left, -length);
    add(handle_right, -length);
    add(handle_right, 0);
  } else {
    add(0, 0);
  }
  add(width, 0);
  for (std::size_t k = teeth; k-- > 0;) {
    add(right[k], height[k]);
    add(left[k], height[k]);
    if (k > 0) {
      add(left[k], base);
      add(right[k - 1], base);
    }
  }
  Rational_point rotation;
  if (bernoulli(rng, 1, 2)) {
    rotation = random_unit_circle_point(rng, 64);
  } else {
    const Rational_point quarter[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    rotation = quarter[uniform_below(rng, 4)];
  }
  const Rational_point offset{Rational(uniform_int(rng, -10000, 10000)), Rational(uniform_int(rng, -10000, 10000))};
  for (Rational_point& p : outline) p = rotate(p, rotation) + offset;
  return without_collinear(outline);
}

namespace {

constexpr mp_bitcnt_t precision_bits = 320;

mpf_class arctan_inverse(unsigned long x) {  // atan(1 / x), x >= 2
  mpf_class sum(0, precision_bits);
  mpf_class power(1, precision_bits);
  power /= x;
  const mpf_class epsilon = mpf_class(1, precision_bits) >> (precision_bits + 8);
  const unsigned long x2 = x * x;
  for (unsigned long k = 0;; ++k) {
    mpf_class term(power / (2 * k + 1), precision_bits);
    if (term < epsilon) break;
    if (k % 2 == 0)
      sum += term;
    else
      sum -= term;
    power /= x2;
  }
  return sum;
}

mpf_class pi_320() {
  mpf_class pi(0, precision_bits);
  pi = 16 * arctan_inverse(5) - 4 * arctan_inverse(239);  // Machin
  return pi;
}

// cos and sin of x, |x| <= pi, by their Taylor series.
void cos_sin(const mpf_class& x, mpf_class& c, mpf_class& s) {
  const mpf_class epsilon = mpf_class(1, precision_bits) >> (precision_bits + 8);
  c = 0;
  s = 0;
  mpf_class term(1, precision_bits);  // x^k / k!
  for (unsigned long k = 0;; ++k) {
    if (k > 8 && abs(term) < epsilon) break;
    switch (k % 4) {
      case 0: c += term; break;
      case 1: s += term; break;
      case 2: c -= term; break;
      default: s -= term; break;
    }
    term = term * x / (k + 1);
  }
}

Rational round_to_6_decimals(const mpf_class& value) {
  mpf_class shifted(value * 1000000 + 0.5, precision_bits);
  shifted = floor(shifted);
  mpz_class integer(shifted);
  Rational r(integer, 1000000);
  r.canonicalize();
  return r;
}

}  // namespace

std::vector<Rational_point> regular_polygon_6dp(int n, const Rational& radius, const Rational& phase_degrees) {
  if (n < 3) throw std::invalid_argument("regular_polygon_6dp: n < 3");
  const mpf_class pi = pi_320();
  mpf_class r(0, precision_bits);
  mpf_set_q(r.get_mpf_t(), radius.get_mpq_t());
  std::vector<Rational_point> outline;
  for (int k = 0; k < n; ++k) {
    // Reduce the angle exactly to [-180, 180) degrees before leaving the rationals.
    Rational degrees = phase_degrees + Rational(360 * k, n);
    degrees.canonicalize();
    mpz_class turns;
    const Rational shifted = (degrees + 180) / 360;
    mpz_fdiv_q(turns.get_mpz_t(), shifted.get_num_mpz_t(), shifted.get_den_mpz_t());
    degrees -= Rational(turns * 360);
    mpf_class angle(0, precision_bits);
    mpf_set_q(angle.get_mpf_t(), degrees.get_mpq_t());
    angle = angle * pi / 180;
    mpf_class c(0, precision_bits), s(0, precision_bits);
    cos_sin(angle, c, s);
    outline.push_back({round_to_6_decimals(r * c), round_to_6_decimals(r * s)});
  }
  return outline;
}

Rational_point random_point_inside_hull(Rng& rng, const std::vector<Rational_point>& points, int max_weight_bits) {
  const std::vector<Rational_point> hull = simple_convex_hull(points);
  if (hull.size() < 3) throw std::invalid_argument("random_point_inside_hull: points are collinear");
  Rational total = 0;
  Rational_point sum{0, 0};
  for (const Rational_point& v : hull) {
    const auto bits = static_cast<unsigned>(uniform_below(rng, static_cast<std::uint64_t>(max_weight_bits) + 1));
    const Rational weight = 1 + static_cast<long>(uniform_below(rng, std::uint64_t{1} << bits));
    total += weight;
    sum = sum + scaled(weight, v);
  }
  return {sum.x / total, sum.y / total};
}

std::vector<Rational_point> random_point_set(Rng& rng, std::size_t n, std::int64_t range) {
  std::vector<Rational_point> points;
  const auto random_coordinate = [&] { return Rational(uniform_int(rng, -range, range)); };
  const std::uint64_t mode = uniform_below(rng, 4);
  if (mode == 0) {  // all on one line
    const Rational_point base{random_coordinate(), random_coordinate()};
    Rational_point step{Rational(uniform_int(rng, -3, 3)), Rational(uniform_int(rng, -3, 3))};
    for (std::size_t i = 0; i < n; ++i) {
      const Rational t = uniform_int(rng, -range, range);
      points.push_back(base + scaled(t, step));
    }
    return points;
  }
  // Random points, plus (modes 2 and 3) runs along a few lines through them.
  for (std::size_t i = 0; i < n; ++i) {
    if (mode >= 2 && i >= 2 && bernoulli(rng, 1, 2)) {
      const Rational_point& a = points[uniform_below(rng, points.size())];
      const Rational_point& b = points[uniform_below(rng, points.size())];
      const Rational t = ratio(uniform_int(rng, -4, 8), 4);
      points.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    } else {
      points.push_back({random_coordinate(), random_coordinate()});
    }
  }
  return points;
}

}  // namespace partfeed::test
