// Tests of the brute-force guillotine-trap checker (src/trap/safety_sweep.h) on hand-computed parts and
// seeded random ones. Expected values are derived in the comments from MODEL.md section 4 and the seed's
// definitions; nothing here uses the fast trap algorithm.
//
// Notation: the part in orientation alpha over T(90 deg, g); t = how far C is past the near cut line,
// s = g - t = how far the far cut line is ahead of C. F = the widest safe gap.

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

namespace {

using partfeed::trap_check::area_centroid;
using partfeed::trap_check::make_outline;
using partfeed::trap_check::Outline;
using partfeed::trap_check::Safety_rule;
using partfeed::trap_check::Sweep_resolution;
using partfeed::trap_check::sweep_passes_trap;
using partfeed::trap_check::sweep_safe_width;
using partfeed::trap_check::widest_gap_of_pairs;
using partfeed::trap_check::Width_bounds;
using Points = std::vector<std::array<double, 2>>;

constexpr double pi = 3.14159265358979323846;
constexpr Safety_rule support = Safety_rule::support_segment;
constexpr Safety_rule physical = Safety_rule::physical;

// Uniform double in [0, 1) from 53 raw bits (platform independent, unlike std::uniform_real_distribution).
double unit(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }
double uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * unit(rng); }

std::string describe(const Outline& o) {
  std::ostringstream out;
  out.precision(17);
  out << "outline:";
  for (const auto& v : o.vertices) out << " (" << v[0] << ", " << v[1] << ")";
  return out.str();
}

// Star-shaped about C (the origin), C strictly inside: angles increasing with gaps below pi.
Outline random_star(std::mt19937_64& rng, int n) {
  Points points;
  const double turn = uniform(rng, 0.0, 2 * pi);
  for (int i = 0; i < n; ++i) {
    const double angle = turn + 2 * pi * (i + 0.8 * unit(rng)) / n;
    const double radius = uniform(rng, 0.3, 1.5);
    points.push_back({radius * std::cos(angle), radius * std::sin(angle)});
  }
  return make_outline(points, {0.0, 0.0});
}

// Convex: points on a random ellipse in angular order; C a random interior point (positive weights).
Outline random_convex(std::mt19937_64& rng, int n) {
  const double a = uniform(rng, 0.5, 2.0), b = uniform(rng, 0.5, 2.0), turn = uniform(rng, 0.0, pi);
  std::vector<double> angles;
  for (int i = 0; i < n; ++i) angles.push_back(2 * pi * (i + 0.7 * unit(rng)) / n);
  Points points;
  double weight_sum = 0.0;
  std::array<double, 2> center{0.0, 0.0};
  for (double angle : angles) {
    const double x = a * std::cos(angle), y = b * std::sin(angle);
    const std::array<double, 2> p{x * std::cos(turn) - y * std::sin(turn), x * std::sin(turn) + y * std::cos(turn)};
    points.push_back(p);
    const double w = uniform(rng, 0.2, 1.0);
    weight_sum += w;
    center[0] += w * p[0];
    center[1] += w * p[1];
  }
  center[0] /= weight_sum;
  center[1] /= weight_sum;
  return make_outline(points, center);
}

bool overlap(const Width_bounds& a, const Width_bounds& b, double slack = 1e-9) {
  return std::max(a.lower, b.lower) <= std::min(a.upper, b.upper) + slack;
}

// The definition, directly: every t in (0, g) has a pair with L >= t and R >= g - t, i.e. (0, g) is covered
// by the closed intervals [g - R_i, L_i].
bool pairs_safe_for(const Points& pairs, double g) {
  std::vector<std::array<double, 2>> intervals;
  for (const auto& p : pairs)
    if (g - p[1] <= p[0]) intervals.push_back({g - p[1], p[0]});
  std::sort(intervals.begin(), intervals.end());
  double reach = 0.0;  // (0, reach] covered so far; need an interval starting at or before 0 first
  bool started = false;
  for (const auto& interval : intervals) {
    if (!started) {
      if (interval[0] > 0.0) return g <= 0.0;
      started = true;
    }
    if (interval[0] > reach) return false;
    reach = std::max(reach, interval[1]);
    if (reach >= g) return true;
  }
  return g <= 0.0 || (started && reach >= g);
}

// The seed's fork: handle x in [-5, 0] x [-0.5, 0.5], crossbar [0, 1] x [-3, 3], tines [1, 5] x [2, 3]
// and [1, 5] x [-3, -2]; counter-clockwise.
const Points fork_points = {{-5, -0.5}, {0, -0.5}, {0, -3}, {5, -3}, {5, -2}, {1, -2},
                            {1, 2},     {5, 2},    {5, 3},  {0, 3},  {0, 0.5}, {-5, 0.5}};

}  // namespace

TEST_CASE("widest_gap_of_pairs: hand examples", "[trap_check]") {
  // F = inf over x > 0 of (x + max{R : L >= x}), max over nothing = 0.
  CHECK(widest_gap_of_pairs({}) == 0.0);
  // One segment (L, R) = (1, 1): x + 1 on (0, 1], then x: inf 1.
  CHECK(widest_gap_of_pairs({{1, 1}}) == Approx(1.0));
  // (1, 3): x + 3 on (0, 1], x beyond: F = L = 1 (falls backward once the near line passes the end behind).
  CHECK(widest_gap_of_pairs({{1, 3}}) == Approx(1.0));
  // (0.25, 0.25) and (1, 0.1): 0 + 0.25, 0.25 + 0.1 = 0.35, 1 -> 0.25.
  CHECK(widest_gap_of_pairs({{0.25, 0.25}, {1, 0.1}}) == Approx(0.25));
  // The fork's two kinds of segments, (1.25, 5) and (5, 1): 0 + 5, 1.25 + 1 = 2.25, 5 -> 2.25.
  CHECK(widest_gap_of_pairs({{1.25, 5}, {5, 1}}) == Approx(2.25));
  // Turning the part by 180 degrees swaps L and R; F does not change (MODEL.md: period 180 deg).
  CHECK(widest_gap_of_pairs({{5, 1.25}, {1, 5}}) == Approx(2.25));
  // Pairs with R = 0 change nothing.
  CHECK(widest_gap_of_pairs({{1.25, 5}, {5, 1}, {7, 0}}) == Approx(2.25));
}

TEST_CASE("widest_gap_of_pairs agrees with the definition on random pair sets", "[trap_check]") {
  // Checks the claim F = inf_x (x + max{R : L >= x}) against the definition (every placement with C over the
  // gap has an active segment) on random finite sets of segments.
  std::mt19937_64 rng(20240611);
  for (int trial = 0; trial < 2000; ++trial) {
    Points pairs;
    const int n = 1 + int(rng() % 8);
    for (int i = 0; i < n; ++i) {
      // Some coordinates on a coarse grid, so that ties occur.
      const bool grid = rng() % 3 == 0;
      pairs.push_back({grid ? double(rng() % 5) : uniform(rng, 0, 4), grid ? double(rng() % 5) : uniform(rng, 0, 4)});
    }
    const double g = widest_gap_of_pairs(pairs);
    INFO("trial " << trial << " F = " << g);
    CHECK(pairs_safe_for(pairs, g * (1 - 1e-9)));
    CHECK_FALSE(pairs_safe_for(pairs, g * (1 + 1e-9) + 1e-12));
  }
}

TEST_CASE("rectangle centred on C: F is half its extent along x", "[trap_check]") {
  // 6 x 2 rectangle, C at its centre. At alpha = 0 the horizontal support segment has L = R = 3, every
  // other has L = R <= 3, so M(x) = 3 for x <= 3 and F = inf(x + 3) = 3 (with C just past the near line, the
  // front must reach across the gap: the part falls forward for g > 3). Physically the same: the strips
  // x <= -t and x >= g - t span the full height, C is in their hull iff both are non-empty, t <= 3 and
  // g - t <= 3 for all t in (0, g). Any centrally symmetric part: the segment through C and the frontmost
  // vertex ends at the rearmost one, so F = half the x-extent = 3 |cos alpha| + |sin alpha|.
  const Outline rectangle = make_outline({{-3, -1}, {3, -1}, {3, 1}, {-3, 1}}, {0, 0});
  for (double alpha : {0.0, pi / 2, pi / 4, 0.3, 2.0, -1.1}) {
    const double expected = 3 * std::abs(std::cos(alpha)) + std::abs(std::sin(alpha));
    for (Safety_rule rule : {support, physical}) {
      INFO("alpha " << alpha << " rule " << int(rule));
      const Width_bounds f = sweep_safe_width(rectangle, alpha, rule);
      CHECK(f.lower <= expected + 1e-12);
      CHECK(f.upper >= expected - 1e-12);
      CHECK(f.upper - f.lower <= 1e-9);  // set by vertex directions / the extent: exact
    }
  }
  CHECK(sweep_safe_width(rectangle, 0.0, support).lower == Approx(3.0));
  CHECK(sweep_safe_width(rectangle, pi / 2, physical).lower == Approx(1.0));  // turned by 90 deg: 2 wide
}

TEST_CASE("triangle with a high C topples before it falls", "[trap_check]") {
  // Base from (-1, -3) to (1, -3), apex (0, 1), C at the origin (given, well above the centroid (0, -5/3)).
  // alpha = 0: extents 1 behind and ahead, so falling alone would allow g = 1. Lines y = k x through C meet
  // the slanted edges y = 1 + 4x and y = 1 - 4x at L = 1 / (4 - k), R = 1 / (4 + k) (|k| <= 3); L grows and R
  // shrinks with k, so M(L(k)) = R(k) and x + M(x) = 8 / (16 - k^2), smallest at k = 0: F = 1/4 + 1/4 = 1/2.
  // Physical: the top of P n {x <= -t} is (-t, 1 - 4t), elevation tan = 1/t - 4; C is under the bridge iff
  // 1/t - 4 + 1/s - 4 >= 0; at t = s = g/2 that is g <= 1/2. Same value (convex part).
  const Outline triangle = make_outline({{-1, -3}, {1, -3}, {0, 1}}, {0, 0});
  for (double alpha : {0.0, pi}) {  // apex up and apex down: period 180 deg
    for (Safety_rule rule : {support, physical}) {
      INFO("alpha " << alpha << " rule " << int(rule));
      const Width_bounds f = sweep_safe_width(triangle, alpha, rule);
      CHECK(f.lower <= 0.5 + 1e-12);
      CHECK(f.upper >= 0.5 - 1e-12);
      CHECK(f.lower >= 0.49);  // physical: one t step (1/400) below
    }
  }
  // Turned by 90 deg: base at x = 3, apex at x = -1, symmetric about the x axis, so C is always between the
  // bridges while both sides touch the track: F = min(extent behind, extent ahead) = 1.
  for (Safety_rule rule : {support, physical}) CHECK(sweep_safe_width(triangle, pi / 2, rule).lower == Approx(1.0));
}

TEST_CASE("equilateral triangle: fall-limited, period 60 deg", "[trap_check]") {
  // Circumradius 1, centroid at the origin, vertices at 90, 210, 330 deg. alpha = 0: base half-width
  // c = sqrt(3)/2 at y = -1/2, apex at y = 1; topple condition (as for the triangle above)
  // 1/t - sqrt(3) + 1/s - sqrt(3) >= 0, i.e. g <= 2/sqrt(3) at t = s; the extent c = 0.866 < 1.155 limits:
  // F(0) = sqrt(3)/2. alpha = 90 deg: apex at (-1, 0), edge x = 1/2 ahead, symmetric about the x axis:
  // F = min(1, 1/2) = 1/2. The triangle's 120 deg symmetry with period 180 deg gives period 60 deg.
  const double h = std::sqrt(3.0) / 2;
  const Outline triangle = make_outline({{0, 1}, {-h, -0.5}, {h, -0.5}}, {0, 0});
  const std::vector<std::array<double, 2>> expected = {
      {0.0, h}, {pi / 6, 0.5}, {pi / 3, h}, {pi / 2, 0.5}, {2 * pi / 3, h}, {-pi / 6, 0.5}};
  for (const auto& [alpha, value] : expected)
    for (Safety_rule rule : {support, physical}) {
      INFO("alpha " << alpha << " rule " << int(rule));
      const Width_bounds f = sweep_safe_width(triangle, alpha, rule);
      CHECK(f.lower <= value + 1e-12);
      CHECK(f.upper >= value - 1e-12);
      CHECK(f.upper - f.lower <= 1e-9);
    }
  std::mt19937_64 rng(77);
  for (int i = 0; i < 10; ++i) {
    const double alpha = uniform(rng, 0, 2 * pi);
    for (Safety_rule rule : {support, physical})
      CHECK(overlap(sweep_safe_width(triangle, alpha, rule), sweep_safe_width(triangle, alpha + pi / 3, rule)));
  }
}

TEST_CASE("fork: the physical rule is more permissive", "[trap_check]") {
  // fork_points, C at (0, 0) (inside P, where handle meets crossbar), alpha = 0. Lines y = m x (m >= 0):
  //   ahead:  m < 0.4 exits the crossbar at x = 1 into the slot: R = 1; 0.4 <= m <= 0.6 leaves the upper tine
  //           through its end x = 5: R = 5 (m = 0.4 is the vertex (5, 2)); m > 0.6: R = 3/m.
  //   behind: leaves the handle through its bottom at x = -0.5/m, or its end: L = min(5, 0.5/m).
  // So (L, R) = (5, 1) for m <= 0.1, (0.5/m, 1) up to m = 0.4, (1.25 .. 0.83, 5) on [0.4, 0.6], then
  // R = 6 L small. M(x) = 5 for x <= 1.25, 1 up to 5: F = 1.25 + 1 = 2.25: with C just over 1.25 past the
  // near line, only the nearly horizontal segments reach the track behind, and they end at the crossbar.
  // Physical: the handle behind (any t <= 5) and both tines ahead (s <= 5) put C between the bridges:
  // F = min(5, 5) = 5.
  const Outline fork = make_outline(fork_points, {0, 0});
  for (double alpha : {0.0, pi}) {
    const Width_bounds s = sweep_safe_width(fork, alpha, support);
    const Width_bounds p = sweep_safe_width(fork, alpha, physical);
    INFO("alpha " << alpha << " support [" << s.lower << ", " << s.upper << "] physical [" << p.lower << ", "
                  << p.upper << "]");
    CHECK(s.lower == Approx(2.25).margin(1e-9));  // the corner (1.25, 5) is sampled exactly (vertex direction)
    CHECK(s.upper >= 2.25);
    CHECK(s.upper <= 2.27);  // the corner next to it overshoots L by one direction step
    CHECK(p.lower == Approx(5.0));
    CHECK(p.upper == Approx(5.0));
  }
}

TEST_CASE("fork with C in the slot (C outside P)", "[trap_check]") {
  // The same outline with C at (2, 0), between the tines (outside P, inside the hull). C-relative: handle
  // x in [-7, -2], crossbar [-2, -1], tines [-1, 3]. Lines y = m x (m >= 0):
  //   ahead:  m < 2/3 passes through the slot and misses: R = 0; 2/3 <= m <= 1 leaves the upper tine at x = 3:
  //           R = 3; m > 1: R = 3/m.
  //   behind: m <= 1.5 leaves the crossbar at x = -2 (or the handle further back if m <= 0.25): L >= 2;
  //           m > 1.5: L = 3/m.
  // Segments with both ends on the track: (2, 3) for m in [2/3, 1], (2, 3/m) up to 1.5, then (3/m, 3/m).
  // M(x) = 3 for x <= 2 and 0 beyond: F = 2. Physical: the handle behind and both tines ahead: F = 3 (falls
  // forward).
  const Outline fork = make_outline(fork_points, {2, 0});
  const Width_bounds s = sweep_safe_width(fork, 0.0, support);
  const Width_bounds p = sweep_safe_width(fork, 0.0, physical);
  CHECK(s.lower == Approx(2.0).margin(1e-9));
  CHECK(s.upper == Approx(2.0).margin(1e-9));
  CHECK(p.lower == Approx(3.0));
  CHECK(p.upper == Approx(3.0));
}

TEST_CASE("crescent with C in its notch", "[trap_check]") {
  // MODEL.md section 4 says the seed's rule can give F = 0 for every orientation where C lies outside P.
  // It cannot while C is strictly inside the hull: then P is in no half-plane bounded by a line through C,
  // the directions from C that meet the (connected) part form an arc longer than 180 deg, so an arc of lines
  // through C meets P on both sides; at any alpha one of them is not vertical and has L, R > 0, so F > 0.
  // F = 0 needs C on the hull boundary, and then the physical rule gives 0 too.
  //
  // (a) A 200-degree band 1.5 <= r <= 2 around C (polygonal, vertices every 10 deg from -100 to 100):
  // C outside P, inside the hull. alpha = 0 (opening backward): the line through the tip vertex at 100 deg
  // meets the band again at the outer vertex at -80 deg: (L, R) = (2 cos 80, 2 cos 80) = the extent behind,
  // so F = 2 cos 80 deg = 0.3473 under both rules. alpha = 90 deg: the line through the vertices at 0 and
  // 180 deg gives F = 2, the extent.
  Points band;
  for (int d = -100; d <= 100; d += 10) band.push_back({2 * std::cos(d * pi / 180), 2 * std::sin(d * pi / 180)});
  for (int d = 100; d >= -100; d -= 10) band.push_back({1.5 * std::cos(d * pi / 180), 1.5 * std::sin(d * pi / 180)});
  const Outline crescent = make_outline(band, {0, 0});
  for (Safety_rule rule : {support, physical}) {
    CHECK(sweep_safe_width(crescent, 0.0, rule).lower == Approx(2 * std::cos(80 * pi / 180)));
    CHECK(sweep_safe_width(crescent, 0.0, rule).upper == Approx(2 * std::cos(80 * pi / 180)));
    CHECK(sweep_safe_width(crescent, pi / 2, rule).lower == Approx(2.0));
  }
  for (int k = 0; k < 72; ++k) {
    const double alpha = k * pi / 36;
    const Width_bounds s = sweep_safe_width(crescent, alpha, support);
    const Width_bounds p = sweep_safe_width(crescent, alpha, physical);
    INFO("alpha " << alpha);
    CHECK(s.lower > 0.3);
    CHECK(s.lower <= p.upper + 1e-12);
  }
  // (b) A U with C on its hull boundary: base [-3, 3] x [-1, 0], horns [-3, -2] x [0, 3] and [2, 3] x [0, 3],
  // C = (0, 3) on the line through the horns' tops. alpha = 0: the horizontal support segment runs along
  // the tops, L = R = 3: F = 3 under both rules (C on the hull's edge counts as safe). alpha = 90 deg: that line
  // is vertical, every other line through C meets P on one side only: the support rule gives 0; but all of P
  // is then ahead of C, so the physical rule gives 0 as well. alpha = 90 - 5.73 deg (0.1 rad): both 3 sin 0.1.
  const Outline u_shape = make_outline({{-3, -1}, {3, -1}, {3, 3}, {2, 3}, {2, 0}, {-2, 0}, {-2, 3}, {-3, 3}}, {0, 3});
  for (Safety_rule rule : {support, physical}) {
    INFO("rule " << int(rule));
    CHECK(sweep_safe_width(u_shape, 0.0, rule).lower == Approx(3.0));
    CHECK(sweep_safe_width(u_shape, pi / 2, rule).upper == Approx(0.0).margin(1e-9));
    CHECK(sweep_safe_width(u_shape, pi / 2 - 0.1, rule).lower == Approx(3 * std::sin(0.1)));
    CHECK(sweep_safe_width(u_shape, pi / 2 - 0.1, rule).upper == Approx(3 * std::sin(0.1)));
  }
}

TEST_CASE("period 180 deg on random star-shaped parts", "[trap_check]") {
  // Turning the part by 180 deg about C swaps L and R of every support segment (and reflects the placements
  // t <-> g - t), so F(alpha + pi) = F(alpha). For the support rule the sampled directions are the same lines,
  // so the bounds agree to rounding; for the physical rule the samples differ and the bounds must overlap.
  std::mt19937_64 rng(180);
  for (int trial = 0; trial < 25; ++trial) {
    const Outline part = random_star(rng, 4 + int(rng() % 9));
    const double alpha = uniform(rng, 0, 2 * pi);
    INFO(describe(part) << " alpha " << alpha);
    const Width_bounds a = sweep_safe_width(part, alpha, support), b = sweep_safe_width(part, alpha + pi, support);
    CHECK(a.lower == Approx(b.lower).margin(1e-9));
    CHECK(a.upper == Approx(b.upper).margin(1e-9));
    CHECK(overlap(sweep_safe_width(part, alpha, physical), sweep_safe_width(part, alpha + pi, physical)));
  }
}

TEST_CASE("convex parts: both rules agree within the bounds", "[trap_check]") {
  std::mt19937_64 rng(3003);
  for (int trial = 0; trial < 30; ++trial) {
    const Outline part = random_convex(rng, 3 + int(rng() % 10));
    const double alpha = uniform(rng, 0, 2 * pi);
    const Width_bounds s = sweep_safe_width(part, alpha, support);
    const Width_bounds p = sweep_safe_width(part, alpha, physical);
    INFO(describe(part) << " alpha " << alpha << " support [" << s.lower << ", " << s.upper << "] physical ["
                        << p.lower << ", " << p.upper << "]");
    CHECK(overlap(s, p));
    CHECK(s.upper - s.lower <= 0.02);
    CHECK(p.upper - p.lower <= 0.02);
  }
}

TEST_CASE("support-safe implies physically safe; bounds of different resolutions overlap", "[trap_check]") {
  std::mt19937_64 rng(4242);
  const Sweep_resolution coarse{90, 40};
  for (int trial = 0; trial < 25; ++trial) {
    const Outline part = random_star(rng, 4 + int(rng() % 9));
    const double alpha = uniform(rng, 0, 2 * pi);
    INFO(describe(part) << " alpha " << alpha);
    const Width_bounds s = sweep_safe_width(part, alpha, support);
    const Width_bounds p = sweep_safe_width(part, alpha, physical);
    CHECK(s.lower <= p.upper + 1e-12);
    CHECK(s.lower <= s.upper);
    CHECK(p.lower <= p.upper);
    // Coarser sampling only widens the bounds; each pair still brackets the same value.
    CHECK(overlap(s, sweep_safe_width(part, alpha, support, coarse)));
    CHECK(overlap(p, sweep_safe_width(part, alpha, physical, coarse)));
  }
}

TEST_CASE("sweep_passes_trap at phi = 90 deg matches the widest gap", "[trap_check]") {
  // The direct sweep (placements along +x, each tested in the track frame) against the formula: passes a
  // gap 2% narrower than the lower bound, fails one 2% wider than the upper bound.
  std::mt19937_64 rng(90);
  std::vector<Outline> parts = {make_outline({{-3, -1}, {3, -1}, {3, 1}, {-3, 1}}, {0, 0}),
                                make_outline({{-1, -3}, {1, -3}, {0, 1}}, {0, 0}), make_outline(fork_points, {0, 0}),
                                make_outline(fork_points, {2, 0})};
  for (int i = 0; i < 6; ++i) parts.push_back(random_star(rng, 5 + int(rng() % 6)));
  for (const Outline& part : parts)
    for (double alpha : {0.0, 0.4, 2.5})
      for (Safety_rule rule : {support, physical}) {
        const Width_bounds f = sweep_safe_width(part, alpha, rule);
        INFO(describe(part) << " alpha " << alpha << " rule " << int(rule) << " F in [" << f.lower << ", "
                            << f.upper << "]");
        CHECK(sweep_passes_trap(part, alpha, pi / 2, 0.98 * f.lower, rule));
        CHECK_FALSE(sweep_passes_trap(part, alpha, pi / 2, 1.02 * f.upper, rule));
      }
  // Hand values: the fork passes a 2.2 gap under the support rule but not 2.3; physically it passes 4.9.
  const Outline fork = make_outline(fork_points, {0, 0});
  CHECK(sweep_passes_trap(fork, 0.0, pi / 2, 2.2, support));
  CHECK_FALSE(sweep_passes_trap(fork, 0.0, pi / 2, 2.3, support));
  CHECK(sweep_passes_trap(fork, 0.0, pi / 2, 4.9, physical));
  CHECK_FALSE(sweep_passes_trap(fork, 0.0, pi / 2, 5.1, physical));
}

TEST_CASE("guillotine principle: P_alpha passes T(phi, g) iff g <= F(alpha + 90 deg - phi)", "[trap_check]") {
  // sweep_passes_trap works in the track frame with the cut's normal (sin phi, -cos phi); the principle is
  // checked against sweep_safe_width at alpha + 90 deg - phi (MODEL.md section 4's sign).
  std::mt19937_64 rng(6);
  std::vector<Outline> parts = {make_outline({{-1, -3}, {1, -3}, {0, 1}}, {0, 0}), make_outline(fork_points, {0, 0}),
                                make_outline({{0, 0}, {4, 0}, {1, 3}}, area_centroid({{0, 0}, {4, 0}, {1, 3}}))};
  for (int i = 0; i < 3; ++i) parts.push_back(random_star(rng, 5 + int(rng() % 6)));
  for (const Outline& part : parts)
    for (double alpha : {0.0, 0.7, 4.0})
      for (double phi : {0.4, 1.2, 2.3, 2.9})
        for (Safety_rule rule : {support, physical}) {
          const Width_bounds f = sweep_safe_width(part, alpha + pi / 2 - phi, rule);
          INFO(describe(part) << " alpha " << alpha << " phi " << phi << " rule " << int(rule) << " F in ["
                              << f.lower << ", " << f.upper << "]");
          CHECK(sweep_passes_trap(part, alpha, phi, 0.98 * f.lower, rule));
          CHECK_FALSE(sweep_passes_trap(part, alpha, phi, 1.02 * f.upper, rule));
        }
  // The sign matters. Triangle (0,0), (4,0), (1,3) about its centroid, alpha = 0, phi = 0.4:
  // F(alpha + 90 deg - phi) = 1.83 but F(alpha - 90 deg + phi) = 1.57. A gap of 1.70 is passed.
  const Outline triangle = parts[2];
  for (Safety_rule rule : {support, physical}) {
    const Width_bounds right = sweep_safe_width(triangle, pi / 2 - 0.4, rule);
    const Width_bounds wrong = sweep_safe_width(triangle, -pi / 2 + 0.4, rule);
    REQUIRE(right.lower > 1.75);
    REQUIRE(wrong.upper < 1.65);
    CHECK(sweep_passes_trap(triangle, 0.0, 0.4, 1.70, rule));
    // And at phi = 2.3 the other way round: F(right) = 1.07, F(wrong) = 1.83; a gap of 1.4 fails.
    REQUIRE(sweep_safe_width(triangle, pi / 2 - 2.3, rule).upper < 1.2);
    REQUIRE(sweep_safe_width(triangle, -pi / 2 + 2.3, rule).lower > 1.7);
    CHECK_FALSE(sweep_passes_trap(triangle, 0.0, 2.3, 1.4, rule));
  }
}

TEST_CASE("invalid input is rejected", "[trap_check]") {
  const Outline square = make_outline({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, {0, 0});
  CHECK_THROWS_AS(sweep_safe_width(Outline{{{0, 0}, {1, 0}}}, 0.0, support), std::invalid_argument);
  CHECK_THROWS_AS(sweep_safe_width(Outline{{{0, 0}, {1, 0}, {NAN, 1}}}, 0.0, support), std::invalid_argument);
  CHECK_THROWS_AS(sweep_safe_width(square, 0.0, support, Sweep_resolution{2, 400}), std::invalid_argument);
  CHECK_THROWS_AS(sweep_safe_width(square, 0.0, physical, Sweep_resolution{1440, 1}), std::invalid_argument);
  CHECK_THROWS_AS(sweep_passes_trap(square, 0.0, 0.0, 1.0, support), std::invalid_argument);
  CHECK_THROWS_AS(sweep_passes_trap(square, 0.0, pi, 1.0, support), std::invalid_argument);
  CHECK_THROWS_AS(sweep_passes_trap(square, 0.0, 1.0, -1.0, physical), std::invalid_argument);
  CHECK(sweep_passes_trap(square, 0.0, 1.0, 0.0, physical));  // no cut
  // Orientation of the input does not matter.
  const Outline clockwise{{{-1, 1}, {1, 1}, {1, -1}, {-1, -1}}};
  for (Safety_rule rule : {support, physical})
    CHECK(sweep_safe_width(clockwise, 0.3, rule).lower == Approx(sweep_safe_width(square, 0.3, rule).lower));
}
