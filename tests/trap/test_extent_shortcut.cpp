// passes_trap's first shortcut (Sweep_shortcuts::extents_first, safety_sweep.h): a part shorter along the
// cut normal than the width, ahead of C or behind it, is rejected before any test. It may only reject what
// the whole test rejects. Compared here, verdict for verdict and under both rules, with the shortcut off, on
// parts built where its rounding room is thinnest: widths at the extents and at the whole test's threshold,
// sides with collinear vertices turned square to the cut (rounding can put a vertex between two corners
// farther out than both), C on or a hair inside the hull's boundary, C outside the part with widths below
// the tolerance, and coordinates near 1e150 and 1e-150 (large and small, still well inside the range where
// the sweep's own products stay finite).
// The parts have integer coordinates (exact in the part frame, up to C's rounding).

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "trap/safety_sweep.h"
#include "comb_outline.h"

namespace {

using partfeed::trap_check::Outline;
using partfeed::trap_check::Safety_rule;
using partfeed::trap_check::Sweep_model;
using partfeed::trap_check::Sweep_shortcuts;
using Integer_point = std::array<std::int64_t, 2>;
using Vec = std::array<double, 2>;

constexpr double pi = 3.14159265358979323846;
constexpr Safety_rule physical = Safety_rule::physical;
constexpr Safety_rule support = Safety_rule::support_segment;

double unit(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }
double uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * unit(rng); }

std::int64_t cross(const Integer_point& o, const Integer_point& a, const Integer_point& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// The exact convex hull (collinear points left out), counter-clockwise: Andrew's monotone chain on integers.
std::vector<Integer_point> exact_hull(std::vector<Integer_point> points) {
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  std::vector<Integer_point> hull(2 * points.size());
  std::size_t k = 0;
  for (const auto& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

// A part with integer vertices and a center of mass c (any real), in the part frame scaled by 2^exponent.
struct Test_part {
  std::string name;
  Outline outline;
};

Test_part make_part(std::string name, const std::vector<Integer_point>& vertices, Vec c, int exponent) {
  Test_part part{std::move(name), {}};
  for (const auto& v : vertices)
    part.outline.vertices.push_back(
        {std::ldexp(double(v[0]) - c[0], exponent), std::ldexp(double(v[1]) - c[1], exponent)});
  return part;
}

// Star-shaped about the origin: angles increasing with gaps below a half turn, radii 2^19 .. 2^20.
std::vector<Integer_point> random_star(std::mt19937_64& rng, int n) {
  std::vector<Integer_point> points;
  const double turn = uniform(rng, 0, 2 * pi);
  for (int i = 0; i < n; ++i) {
    const double angle = turn + 2 * pi * (i + 0.8 * unit(rng)) / n, radius = uniform(rng, 0x1p19, 0x1p20);
    points.push_back({std::llround(radius * std::cos(angle)), std::llround(radius * std::sin(angle))});
  }
  return points;
}

// A comb standing on its base, teeth of random widths and heights: not star-shaped, C may lie in a notch.
std::vector<Integer_point> random_comb(std::mt19937_64& rng) {
  const int teeth = 2 + int(rng() % 4);
  const std::int64_t base = 1000 + std::int64_t(rng() % 4000);
  std::int64_t x = 0;
  std::vector<std::array<std::int64_t, 3>> spans;
  for (int i = 0; i < teeth; ++i) {
    const std::int64_t x0 = x + (i == 0 ? 0 : 500 + std::int64_t(rng() % 3000));
    const std::int64_t x1 = x0 + 500 + std::int64_t(rng() % 2500);
    spans.push_back({x0, x1, base + 1000 + std::int64_t(rng() % 12000)});
    x = x1;
  }
  return partfeed::test::comb_outline(spans, base);
}

// A rectangle with extra vertices along its sides (the hull leaves them out), its sides along a Pythagorean
// direction (u, v) / |(u, v)|, so that a side can stand square to the cut while its vertices' coordinates
// along the cut normal round differently: corners at 0, a, a + b, b.
std::vector<Integer_point> rectangle_with_collinear_vertices(std::mt19937_64& rng) {
  static const std::int64_t directions[][2] = {{1, 0}, {3, 4}, {5, 12}, {8, 15}};
  const auto& [u, v] = directions[rng() % 4];
  const int per_side = 1 + int(rng() % 4);
  const std::int64_t length = (per_side + 1) * (100 + std::int64_t(rng() % 400));
  const std::int64_t width = (per_side + 1) * (100 + std::int64_t(rng() % 400));
  const Integer_point a{u * length, v * length}, b{-v * width, u * width};
  std::vector<Integer_point> points;
  const Integer_point corners[] = {{0, 0}, a, {a[0] + b[0], a[1] + b[1]}, b};
  for (int side = 0; side < 4; ++side) {
    const Integer_point& p = corners[side];
    const Integer_point& q = corners[(side + 1) % 4];
    for (int k = 0; k <= per_side; ++k)
      points.push_back({p[0] + (q[0] - p[0]) * k / (per_side + 1), p[1] + (q[1] - p[1]) * k / (per_side + 1)});
  }
  return points;
}

// A convex polygon: integer points near an ellipse, their exact hull.
std::vector<Integer_point> random_convex(std::mt19937_64& rng) {
  const double a = uniform(rng, 0x1p18, 0x1p20), b = uniform(rng, 0x1p18, 0x1p20), turn = uniform(rng, 0, pi);
  const int n = 4 + int(rng() % 30);
  std::vector<Integer_point> points;
  for (int i = 0; i < n; ++i) {
    const double angle = 2 * pi * (i + 0.7 * unit(rng)) / n, x = a * std::cos(angle), y = b * std::sin(angle);
    points.push_back({std::llround(x * std::cos(turn) - y * std::sin(turn)),
                      std::llround(x * std::sin(turn) + y * std::cos(turn))});
  }
  return exact_hull(points);
}

// A point on the boundary of the vertices' hull (the midpoint of a random hull edge), moved inward by
// `inward` (of the edge's length; 0: on the boundary).
Vec on_hull_boundary(std::mt19937_64& rng, const std::vector<Integer_point>& vertices, double inward) {
  const auto hull = exact_hull(vertices);
  const std::size_t i = std::size_t(rng() % hull.size());
  const Integer_point& a = hull[i];
  const Integer_point& b = hull[(i + 1) % hull.size()];
  // The inward normal of a counter-clockwise edge, (-dy, dx), times `inward`.
  return {0.5 * double(a[0] + b[0]) - inward * double(b[1] - a[1]),
          0.5 * double(a[1] + b[1]) + inward * double(b[0] - a[0])};
}

std::vector<Test_part> test_parts(std::mt19937_64& rng) {
  std::vector<Test_part> parts;
  const int exponents[] = {0, 0, 480, -520};  // about 1e150 and 1e-150 (the parts reach 2^20)
  for (int i = 0; i < 64; ++i) {
    const int exponent = exponents[i % 4];
    std::vector<Integer_point> vertices;
    Vec c{0, 0};
    std::string kind;
    switch (i % 8) {
      case 0:
      case 1:
        vertices = random_star(rng, 5 + int(rng() % 25));
        kind = "star";
        break;
      case 2:
        vertices = random_comb(rng);
        c = {double(vertices[1][0]) * uniform(rng, 0.2, 0.8), double(vertices[2][1]) * uniform(rng, 0.1, 0.6)};
        kind = "comb";
        break;
      case 3: {
        vertices = rectangle_with_collinear_vertices(rng);
        const Integer_point& far = vertices[vertices.size() / 2];  // the corner a + b
        // Centred (then symmetric through C: the extents ahead and behind are equal, to the bit) or not.
        const double w = i % 16 < 8 ? 0.5 : uniform(rng, 0.3, 0.7);
        c = {std::round(2 * w * double(far[0])) / 2, std::round(2 * w * double(far[1])) / 2};
        kind = "rectangle with collinear vertices";
        break;
      }
      case 4:
        vertices = random_star(rng, 5 + int(rng() % 12));
        c = on_hull_boundary(rng, vertices, 0);
        kind = "star, C on its hull's boundary";
        break;
      case 5:
        vertices = random_comb(rng);
        c = on_hull_boundary(rng, vertices, 0x1p-44);  // up to about 6e-14 of its size inside
        kind = "comb, C a hair inside its hull";
        break;
      default:
        vertices = random_convex(rng);
        c = {double(vertices[0][0] + vertices[1][0] + vertices[2][0]) / 3,
             double(vertices[0][1] + vertices[1][1] + vertices[2][1]) / 3};
        kind = "convex";
        break;
    }
    std::ostringstream name;
    name << "part " << i << " (" << kind << ", scale 2^" << exponent << ")";
    parts.push_back(make_part(name.str(), vertices, c, exponent));
  }
  return parts;
}

// The extent of the outline behind C along the unit normal m (the widths at which a side empties; negative
// where the whole outline lies ahead of C).
double extent_behind(const Outline& outline, const Vec& m) {
  double least = INFINITY;
  for (const Vec& v : outline.vertices) least = std::min(least, v[0] * m[0] + v[1] * m[1]);
  return -least;
}


// The orientation that turns edge e of the outline square to a cut at angle phi: the cut normal, at angle
// phi - 90 deg - alpha in the part frame, along one of the edge's two normals (picked by `rng`).
double square_to_edge(const Outline& outline, std::size_t e, double phi, std::mt19937_64& rng) {
  const Vec& p = outline.vertices[e];
  const Vec& q = outline.vertices[(e + 1) % outline.vertices.size()];
  const double normal = std::atan2(q[1] - p[1], q[0] - p[0]) + pi / 2 * double(1 + 2 * (rng() % 2));
  return phi - pi / 2 - normal;
}

// The cut normal in the part frame, as passes_trap makes it.
Vec cut_normal(double alpha, double phi) {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  const Vec m_track{std::sin(phi), -std::cos(phi)};
  return {ca * m_track[0] + sa * m_track[1], -sa * m_track[0] + ca * m_track[1]};
}

// The verdicts of both models, and whether the shortcut's test holds, counted.
struct Comparison {
  int compared = 0, rejected = 0, shorter = 0;
  void compare(const Sweep_model& whole, const Sweep_model& fast, double alpha, double phi, double width,
               Safety_rule rule) {
    const bool expected = whole.passes_trap(alpha, phi, width, rule);
    const bool too_short = whole.shorter_than_cut(alpha, phi, width, rule);
    CHECK(fast.passes_trap(alpha, phi, width, rule) == expected);
    if (too_short) CHECK_FALSE(expected);
    ++compared;
    rejected += !expected;
    shorter += too_short;
  }
};

}  // namespace

TEST_CASE("the extents shortcut changes no verdict, at the threshold and beside it", "[trap_check][shortcut]") {
  std::mt19937_64 rng(20261213);
  Comparison physical_rule, support_rule;
  for (const Test_part& part : test_parts(rng)) {
    const Outline& outline = part.outline;
    const Sweep_model whole(outline, {}, Sweep_shortcuts{false}), fast(outline);
    for (int i = 0; i < 8; ++i) {
      const double phi = i < 4 ? pi / 2 : uniform(rng, 0.2, pi - 0.2);
      // The cut normal (part frame) at angle phi - 90 deg - alpha: square to a random edge of the part (to
      // the bit, or a hair beside it), or to an axis, or anywhere.
      const std::size_t e = std::size_t(rng() % outline.vertices.size());
      const double square = square_to_edge(outline, e, phi, rng);
      const double hair = uniform(rng, -1, 1) * std::pow(10.0, -double(10 + rng() % 7));
      const double alpha = i < 1   ? (pi / 2) * double(rng() % 4)
                           : i < 3 ? square
                           : i < 6 ? square + hair
                                   : uniform(rng, -4, 4);
      const Vec m = cut_normal(alpha, phi);
      const double behind = extent_behind(outline, m), ahead = extent_behind(outline, {-m[0], -m[1]});
      for (Safety_rule rule : {physical, support}) {
        // The whole test's threshold by bisection (its verdict is monotone in the width up to the placements'
        // steps, enough to land where it changes), then widths at it, beside it, at the extents and anywhere.
        double safe = 0, unsafe = 2 * std::max(behind, ahead);
        for (int step = 0; step < 60; ++step) {
          const double middle = 0.5 * (safe + unsafe);
          (whole.passes_trap(alpha, phi, middle, rule) ? safe : unsafe) = middle;
        }
        std::vector<double> widths{safe, unsafe, std::nextafter(safe, 0.0), std::nextafter(unsafe, 2 * unsafe)};
        for (double extent : {behind, ahead})
          for (double f : {0.0, 1e-15, 1e-13, 1e-11, 1e-9})
            for (double sign : {-1.0, 1.0}) widths.push_back(extent * (1 + sign * f));
        for (double f : {1e-9, 1e-3, 0.1})
          for (double sign : {-1.0, 1.0}) widths.push_back(safe * (1 + sign * f));
        for (int k = 0; k < 4; ++k) widths.push_back(uniform(rng, 0, 1.5) * std::max(behind, ahead));
        Comparison& comparison = rule == physical ? physical_rule : support_rule;
        for (double width : widths) {
          if (!(width >= 0) || !std::isfinite(width)) continue;
          INFO(part.name << ": " << (rule == physical ? "physical" : "support") << " rule, alpha " << alpha
                         << " phi " << phi << " width " << width << " (threshold in [" << safe << ", " << unsafe
                         << "], extents " << behind << " behind, " << ahead << " ahead)");
          comparison.compare(whole, fast, alpha, phi, width, rule);
        }
      }
    }
  }
  for (const Comparison* c : {&physical_rule, &support_rule}) {
    INFO("verdicts compared " << c->compared << ", rejected " << c->rejected << ", by the shortcut " << c->shorter);
    CHECK(c->compared > 10000);
    CHECK(c->shorter > c->compared / 4);
    CHECK(c->rejected > c->shorter);  // and others rejected by the whole test
  }
}

TEST_CASE("the extents shortcut changes no verdict where a collinear vertex rounds beyond the corners",
          "[trap_check][shortcut]") {
  // Rectangles centred on C with vertices along their sides, turned square to a side: the side's vertices
  // lie level along the cut normal, and rounding can put one between the corners farther out than both
  // (7 of these 600). At the width of the corners' extent the whole test sees that one vertex beyond
  // the near cut line at the last placement; the shortcut must see it too.
  std::mt19937_64 rng(4242);
  Comparison comparison;
  int beyond_corners = 0;
  for (int i = 0; i < 600; ++i) {
    const std::vector<Integer_point> vertices = rectangle_with_collinear_vertices(rng);
    const Integer_point& far = vertices[vertices.size() / 2];
    const Test_part part = make_part("rectangle", vertices, {0.5 * double(far[0]), 0.5 * double(far[1])},
                                     i % 3 == 0 ? 0 : (i % 3 == 1 ? 480 : -520));
    const Outline& outline = part.outline;
    const Sweep_model whole(outline, {}, Sweep_shortcuts{false}), fast(outline);
    const std::size_t e = std::size_t(rng() % outline.vertices.size());
    const double phi = i % 2 == 0 ? pi / 2 : uniform(rng, 0.2, pi - 0.2);
    const double alpha = square_to_edge(outline, e, phi, rng);
    const Vec m = cut_normal(alpha, phi);
    const double extent = extent_behind(outline, m);
    // The four corners' extent (vertices 0, n/4, n/2, 3n/4).
    double corners_extent = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const Vec& v = outline.vertices[k * outline.vertices.size() / 4];
      corners_extent = std::max(corners_extent, -(v[0] * m[0] + v[1] * m[1]));
    }
    beyond_corners += extent > corners_extent;
    for (Safety_rule rule : {physical, support})
      for (double width : {extent, std::nextafter(extent, 0.0), std::nextafter(extent, 2 * extent), corners_extent}) {
        INFO("part " << i << ": alpha " << alpha << " phi " << phi << " width " << width << " extent " << extent
                     << " (the corners' " << corners_extent << ")");
        comparison.compare(whole, fast, alpha, phi, width, rule);
      }
  }
  INFO("cases with a vertex rounded beyond the corners: " << beyond_corners);
  CHECK(beyond_corners >= 3);
}

TEST_CASE("the extents shortcut changes no verdict where C lies outside the part's extent", "[trap_check][shortcut]") {
  // (A review's case.) A square wholly ahead of C: every support segment's rear reach is 0, clamped, and
  // the whole support test still counts one as active for a width within the tolerance (about 2e-12 here);
  // the shortcut must compare the width with 0, not with the negative extent behind. Then the same with
  // the square turned about C, and at widths from far below the tolerance to beyond the part.
  Outline square{{{1, -0.5}, {2, -0.5}, {2, 0.5}, {1, 0.5}}};
  const Sweep_model whole(square, {}, Sweep_shortcuts{false}), fast(square);
  CHECK(whole.passes_trap(0, pi / 2, 1e-13, support));
  CHECK(fast.passes_trap(0, pi / 2, 1e-13, support));
  std::mt19937_64 rng(77);
  Comparison comparison;
  for (int i = 0; i < 200; ++i) {
    const double alpha = i < 4 ? (pi / 2) * i : uniform(rng, -4, 4), phi = i % 2 ? pi / 2 : uniform(rng, 0.2, pi - 0.2);
    for (double width : {1e-14, 1e-13, 2e-12, 2.2e-12, 1e-11, 3e-11, 1e-9, 0.5, 1.5, 2.5})
      for (Safety_rule rule : {physical, support}) {
        INFO("alpha " << alpha << " phi " << phi << " width " << width);
        comparison.compare(whole, fast, alpha, phi, width, rule);
      }
  }
  INFO("rejected " << comparison.rejected << ", by the shortcut " << comparison.shorter);
  CHECK(comparison.shorter > 0);
  CHECK(comparison.rejected < comparison.compared);
}

TEST_CASE("a cut narrower than the step between doubles' inverses is tested without a fault", "[trap_check]") {
  // (A review's case.) With a width near 1e-310 the cuts' spacing has no finite inverse; a vertex exactly on
  // the first cut made the profile's first guess NaN, cast to an index (AddressSanitizer: out of bounds).
  const double w = 1e-310;
  const Outline part{{{-w, 0}, {1, -1}, {1, 1}}};
  for (const Sweep_shortcuts& shortcuts : {Sweep_shortcuts{true}, Sweep_shortcuts{false}}) {
    const Sweep_model model(part, {}, shortcuts);
    CHECK(model.passes_trap(0, pi / 2, w, physical));  // C on the cut line's edge, the part all around it
  }
}
