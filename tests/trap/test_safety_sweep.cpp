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
#include "comb_outline.h"

namespace {

using partfeed::trap_check::area_centroid;
using partfeed::trap_check::make_outline;
using partfeed::trap_check::Outline;
using partfeed::trap_check::Safety_rule;
using partfeed::trap_check::Sweep_model;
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


// ---- Reference: the previous brute-force implementation ---------------------------------------------------
// Every ray cast against every edge (edge parameter tolerance 1e-12), directions sampled in the track frame,
// the physical rule by clipping the whole polygon per test, sweep_passes_trap in the track frame with the
// general normal and the largest angular gap. O(n (D + n)) per call; kept here to check Sweep_model against.
namespace legacy {

using Vec = std::array<double, 2>;
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1]; }
double cross(const Vec& a, const Vec& b) { return a[0] * b[1] - a[1] * b[0]; }
double norm(const Vec& a) { return std::hypot(a[0], a[1]); }
Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1]}; }
Vec neg(const Vec& a) { return {-a[0], -a[1]}; }

std::vector<Vec> rotated(const Outline& outline, double alpha) {
  const double c = std::cos(alpha), s = std::sin(alpha);
  std::vector<Vec> result;
  for (const Vec& v : outline.vertices) result.push_back({c * v[0] - s * v[1], s * v[0] + c * v[1]});
  return result;
}

double size_of(const std::vector<Vec>& points) {
  double scale = 0.0;
  for (const Vec& p : points) scale = std::max(scale, norm(p));
  return scale;
}

double ray_reach(const std::vector<Vec>& polygon, const Vec& u) {
  double best = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec& p = polygon[i];
    const Vec d = sub(polygon[(i + 1) % n], p);
    const double denominator = cross(u, d);
    if (std::abs(denominator) <= 1e-14 * norm(d)) continue;
    const double lambda = cross(p, u) / denominator;
    if (lambda < -1e-12 || lambda > 1.0 + 1e-12) continue;
    best = std::max(best, cross(p, d) / denominator);
  }
  return best;
}

struct Sample {
  double delta, behind, ahead;
};
struct Frame {
  Vec m, across;
};

Sample evaluate(const std::vector<Vec>& polygon, const Frame& frame, double delta, const Vec& u) {
  const double k = std::max(0.0, dot(u, frame.m));
  return {delta, ray_reach(polygon, neg(u)) * k, ray_reach(polygon, u) * k};
}

Vec direction_at(const Frame& frame, double delta) {
  if (delta <= -pi / 2) return neg(frame.across);
  if (delta >= pi / 2) return frame.across;
  const double c = std::cos(delta), s = std::sin(delta);
  return {c * frame.m[0] + s * frame.across[0], c * frame.m[1] + s * frame.across[1]};
}

std::vector<Sample> sample_directions(const std::vector<Vec>& polygon, const Frame& frame, int directions) {
  const double scale = size_of(polygon);
  std::vector<std::pair<double, Vec>> events;
  for (const Vec& p : polygon) {
    const double r = norm(p);
    if (r <= 1e-12 * scale) continue;
    Vec u{p[0] / r, p[1] / r};
    if (dot(u, frame.m) < 0.0) u = neg(u);
    events.emplace_back(std::atan2(dot(u, frame.across), dot(u, frame.m)), u);
  }
  std::sort(events.begin(), events.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<double> event_angles;
  for (const auto& e : events) event_angles.push_back(e.first);
  std::vector<std::pair<double, Vec>> all = events;
  for (int k = 0; k <= directions; ++k) {
    const double delta = k == 0 ? -pi / 2 : (k == directions ? pi / 2 : pi * (double(k) / directions - 0.5));
    const auto it = std::lower_bound(event_angles.begin(), event_angles.end(), delta);
    const bool near_event = (it != event_angles.end() && *it - delta < 1e-9) ||
                            (it != event_angles.begin() && delta - *(it - 1) < 1e-9);
    if (!near_event) all.emplace_back(delta, direction_at(frame, delta));
  }
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Sample> samples;
  for (const auto& [delta, u] : all) samples.push_back(evaluate(polygon, frame, delta, u));
  return samples;
}

void clip_points(const std::vector<Vec>& polygon, const Vec& m, double level, int side, std::vector<Vec>& out) {
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec& p = polygon[i];
    const double xp = dot(p, m) - level;
    if ((side < 0 && xp <= 0.0) || (side > 0 && xp >= 0.0)) out.push_back(p);
    const Vec& q = polygon[(i + 1) % n];
    const double xq = dot(q, m) - level;
    if ((xp < 0.0 && xq > 0.0) || (xp > 0.0 && xq < 0.0)) {
      const double w = xp / (xp - xq);
      out.push_back({p[0] + w * (q[0] - p[0]), p[1] + w * (q[1] - p[1])});
    }
  }
}

bool origin_in_hull(const std::vector<Vec>& points, double length_tolerance) {
  std::vector<double> angles;
  for (const Vec& p : points) {
    if (norm(p) <= length_tolerance) return true;
    angles.push_back(std::atan2(p[1], p[0]));
  }
  if (angles.size() < 2) return false;
  std::sort(angles.begin(), angles.end());
  double largest_gap = 2 * pi - (angles.back() - angles.front());
  for (std::size_t i = 0; i + 1 < angles.size(); ++i) largest_gap = std::max(largest_gap, angles[i + 1] - angles[i]);
  return largest_gap <= pi + 1e-12;
}

bool physical_safe_axis(const std::vector<Vec>& polygon, double t, double s, double tolerance) {
  std::vector<Vec> behind, ahead;
  clip_points(polygon, {1.0, 0.0}, -t, -1, behind);
  clip_points(polygon, {1.0, 0.0}, s, +1, ahead);
  if (behind.empty() || ahead.empty()) return false;
  double max_a = -pi, min_a = pi, max_b = -pi, min_b = pi;
  for (const Vec& a : behind) {
    if (norm(a) <= tolerance) return true;
    max_a = std::max(max_a, std::atan2(a[1], -a[0]));
    min_a = std::min(min_a, std::atan2(a[1], -a[0]));
  }
  for (const Vec& b : ahead) {
    if (norm(b) <= tolerance) return true;
    max_b = std::max(max_b, std::atan2(b[1], b[0]));
    min_b = std::min(min_b, std::atan2(b[1], b[0]));
  }
  return max_a + max_b >= -1e-12 && min_a + min_b <= 1e-12;
}

Width_bounds physical_width(const std::vector<Vec>& polygon, int placements) {
  const double scale = size_of(polygon), tolerance = 1e-12 * scale;
  double min_x = INFINITY, max_x = -INFINITY;
  for (const Vec& p : polygon) {
    min_x = std::min(min_x, p[0]);
    max_x = std::max(max_x, p[0]);
  }
  const double behind_extent = -min_x, ahead_extent = max_x;
  if (!(behind_extent > 0.0) || !(ahead_extent > 0.0)) return {0.0, 0.0};
  std::vector<double> ts;
  for (int k = 0; k <= placements; ++k) ts.push_back(k == placements ? behind_extent : behind_extent * k / placements);
  for (const Vec& p : polygon)
    if (p[0] < 0.0) ts.push_back(-p[0]);
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  Points lower_pairs, upper_pairs;
  double previous_high = ahead_extent;
  for (std::size_t k = 0; k < ts.size(); ++k) {
    const double t = ts[k];
    double low, high;
    if (!physical_safe_axis(polygon, t, 0.0, tolerance)) {
      low = high = 0.0;
    } else if (physical_safe_axis(polygon, t, ahead_extent, tolerance)) {
      low = high = ahead_extent;
    } else {
      low = 0.0;
      high = ahead_extent;
      for (int i = 0; i < 200 && high - low > 1e-10 * scale; ++i) {
        const double mid = 0.5 * (low + high);
        (physical_safe_axis(polygon, t, mid, tolerance) ? low : high) = mid;
      }
    }
    lower_pairs.push_back({t, low});
    if (k > 0) upper_pairs.push_back({t, previous_high});
    previous_high = high;
  }
  return {widest_gap_of_pairs(lower_pairs), widest_gap_of_pairs(upper_pairs)};
}

Width_bounds safe_width(const Outline& outline, double alpha, Safety_rule rule, const Sweep_resolution& res = {}) {
  const std::vector<Vec> polygon = rotated(outline, alpha);
  Width_bounds raw{0.0, 0.0};
  if (rule == Safety_rule::support_segment) {
    const std::vector<Sample> samples = sample_directions(polygon, {{1.0, 0.0}, {0.0, 1.0}}, res.directions);
    Points lower_pairs, upper_pairs;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      lower_pairs.push_back({samples[i].behind, samples[i].ahead});
      if (i + 1 < samples.size())
        upper_pairs.push_back({std::max(samples[i].behind, samples[i + 1].behind),
                               std::max(samples[i].ahead, samples[i + 1].ahead)});
    }
    raw = {widest_gap_of_pairs(lower_pairs), widest_gap_of_pairs(upper_pairs)};
  } else {
    raw = physical_width(polygon, res.placements);
  }
  const double pad = 1e-12 * size_of(polygon);
  return {std::max(0.0, raw.lower - pad), raw.upper + pad};
}

bool support_active(const std::vector<Vec>& polygon, const Frame& frame, const std::vector<Sample>& samples,
                    double need_behind, double need_ahead, double tolerance) {
  const auto active = [&](double behind, double ahead) {
    return behind >= need_behind - tolerance && ahead >= need_ahead - tolerance;
  };
  for (const Sample& s : samples)
    if (active(s.behind, s.ahead)) return true;
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
    const Sample& a = samples[i];
    const Sample& b = samples[i + 1];
    if (!active(std::max(a.behind, b.behind), std::max(a.ahead, b.ahead))) continue;
    std::vector<std::pair<Sample, Sample>> stack{{a, b}};
    int evaluations = 0;
    while (!stack.empty() && evaluations < 4000) {
      const auto [lo, hi] = stack.back();
      stack.pop_back();
      if (hi.delta - lo.delta < 1e-11) continue;
      const double delta = 0.5 * (lo.delta + hi.delta);
      const Sample mid = evaluate(polygon, frame, delta, direction_at(frame, delta));
      ++evaluations;
      if (active(mid.behind, mid.ahead)) return true;
      if (active(std::max(lo.behind, mid.behind), std::max(lo.ahead, mid.ahead))) stack.push_back({lo, mid});
      if (active(std::max(mid.behind, hi.behind), std::max(mid.ahead, hi.ahead))) stack.push_back({mid, hi});
    }
  }
  return false;
}

bool passes_trap(const Outline& outline, double alpha, double phi, double width, Safety_rule rule,
                 const Sweep_resolution& res = {}) {
  if (width == 0.0) return true;
  const std::vector<Vec> shape = rotated(outline, alpha);
  const double tolerance = 1e-12 * size_of(shape);
  const Frame frame{{std::sin(phi), -std::cos(phi)}, {std::cos(phi), std::sin(phi)}};
  double min_y = INFINITY;
  for (const Vec& p : shape) min_y = std::min(min_y, p[1]);
  const double center_y = -min_y;
  std::vector<Sample> samples;
  if (rule == Safety_rule::support_segment) samples = sample_directions(shape, frame, res.directions);
  std::vector<Vec> world(shape.size()), clipped;
  for (int k = 0; k <= res.placements; ++k) {
    const double offset = k == res.placements ? width : width * k / res.placements;
    const Vec center{(offset - center_y * frame.m[1]) / frame.m[0], center_y};
    const double c_m = dot(center, frame.m);
    bool safe;
    if (rule == Safety_rule::support_segment) {
      safe = support_active(shape, frame, samples, c_m, width - c_m, tolerance);
    } else {
      for (std::size_t i = 0; i < shape.size(); ++i) world[i] = {shape[i][0] + center[0], shape[i][1] + center[1]};
      clipped.clear();
      clip_points(world, frame.m, 0.0, -1, clipped);
      const std::size_t behind_count = clipped.size();
      clip_points(world, frame.m, width, +1, clipped);
      const bool both = behind_count > 0 && clipped.size() > behind_count;
      for (Vec& p : clipped) p = sub(p, center);
      safe = both && origin_in_hull(clipped, tolerance);
    }
    if (!safe) return false;
  }
  return true;
}

}  // namespace legacy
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

// A comb: a base [0, w] x [0, h] with teeth of random widths and heights standing on it; C its area centroid
// (inside the base or a tooth, or in a notch between teeth). Not star-shaped about C in general.
Outline random_comb(std::mt19937_64& rng) {
  const int teeth = 2 + int(rng() % 5);
  const double h = uniform(rng, 0.2, 0.8);
  double x = 0.0;
  std::vector<std::array<double, 3>> spans;  // x0, x1, height of each tooth
  for (int i = 0; i < teeth; ++i) {
    const double x0 = x + (i == 0 ? 0.0 : uniform(rng, 0.1, 0.6)), x1 = x0 + uniform(rng, 0.1, 0.5);
    spans.push_back({x0, x1, h + uniform(rng, 0.3, 2.5)});
    x = x1;
  }
  const Points points = partfeed::test::comb_outline(spans, h);
  return make_outline(points, area_centroid(points));
}

// The reviewer's 14-vertex part (C at its center of mass) and its orientation 2 (alpha = 270 deg minus the
// stable edge's normal): F = 317099.565, set by a segment whose behind-end is the last one in reach, so the
// unsafe placements at g = 317500 span only about 400 of travel -- less than one evenly spaced step (794).
const Points reviewer_star = {
    {-61695.807407407403, 365396.22222222219},  {613614.19259259256, 514424.22222222219},
    {-31952.807407407407, 1286374.222222222},   {-238789.80740740738, 802276.22222222213},
    {-638724.80740740732, 741821.22222222213},  {-830962.80740740732, 877160.22222222213},
    {-836534.80740740732, 314177.22222222219},  {-837471.80740740732, 147232.22222222222},
    {-966323.80740740732, -235120.77777777775}, {-430082.80740740738, -236534.77777777775},
    {-409766.80740740738, -269571.77777777775}, {-131165.80740740738, 222525.22222222222},
    {118037.19259259259, 181036.22222222222},   {615163.19259259256, 252012.22222222222}};
constexpr double reviewer_alpha = 1.6918975944784971;

TEST_CASE("regression: passes_trap fails a gap just above F whose unsafe placements fall between steps",
          "[trap_check][regression]") {
  const Outline part{reviewer_star};
  const Width_bounds f = sweep_safe_width(part, reviewer_alpha, support);
  REQUIRE(f.lower == Approx(317099.565).epsilon(1e-8));
  REQUIRE(f.upper == Approx(317099.565).epsilon(1e-8));
  CHECK(sweep_passes_trap(part, reviewer_alpha, pi / 2, 0.999 * f.lower, support));
  CHECK_FALSE(sweep_passes_trap(part, reviewer_alpha, pi / 2, 317500, support));
  CHECK_FALSE(sweep_passes_trap(part, reviewer_alpha, pi / 2, 1.0001 * f.upper, support));
  // Same at any placement count (the miss did not depend on the placements being coarse only).
  for (int placements : {2, 7, 400, 4001}) {
    const Sweep_model model(part, Sweep_resolution{1440, placements});
    INFO("placements " << placements);
    CHECK(model.passes_trap(reviewer_alpha, pi / 2, 0.999 * f.lower, support));
    CHECK_FALSE(model.passes_trap(reviewer_alpha, pi / 2, 1.0001 * f.upper, support));
  }
  // And through the guillotine principle: T(phi, g) with alpha + 90 deg - phi = reviewer_alpha.
  for (double phi : {0.3, 1.0, 2.2, 2.8}) {
    const double alpha = reviewer_alpha - pi / 2 + phi;
    INFO("phi " << phi);
    CHECK(sweep_passes_trap(part, alpha, phi, 0.999 * f.lower, support));
    CHECK_FALSE(sweep_passes_trap(part, alpha, phi, 317500, support));
  }
}

TEST_CASE("passes_trap is tight against safe_width: 0.999 lower passes, 1.001 upper fails", "[trap_check]") {
  // MODEL.md section 4: P_alpha passes T(phi, g) iff g <= F(alpha + 90 deg - phi); at phi = 90 deg the direct
  // sweep and the formula describe the same gap, so they must agree up to the bounds' width (0.1% margins).
  std::mt19937_64 rng(1001);
  std::vector<Outline> parts{Outline{reviewer_star}};
  for (int i = 0; i < 12; ++i) parts.push_back(random_star(rng, 5 + int(rng() % 20)));
  for (int i = 0; i < 12; ++i) parts.push_back(random_comb(rng));
  int checked = 0;
  for (const Outline& part : parts) {
    const Sweep_model model(part);
    for (int i = 0; i < 6; ++i) {
      const double alpha = uniform(rng, -4, 4);
      const double phi = i < 3 ? pi / 2 : uniform(rng, 0.15, pi - 0.15);
      const Width_bounds f = model.safe_width(alpha + pi / 2 - phi, support);
      INFO(describe(part) << " alpha " << alpha << " phi " << phi << " F in [" << f.lower << ", " << f.upper << "]");
      if (f.lower > 0.0) CHECK(model.passes_trap(alpha, phi, 0.999 * f.lower, support));
      if (f.upper > 0.0) CHECK_FALSE(model.passes_trap(alpha, phi, 1.001 * f.upper, support));
      ++checked;
    }
  }
  CHECK(checked == 150);
}

// A fuzzed hexagon with one vertex drawn out 1.18e8 into a needle: at phi = 44.979 deg its orientation 2
// (alpha = 0.038968 deg) has F = 27807094 (the sweep at 64 times the directions: [27806146, 27807094]), yet
// the direct test at the default resolution passed a cut of 27811774, 4680 wider: F is set inside a piece
// between two sampled lines, where L + R has its least value, and the unsafe placements around that L span
// less than one evenly spaced step (69500).
const Points needle_hexagon = {{11, 0}, {5, 8.660254}, {-5, 8.660254}, {-118000000, 0.004}, {-2, -4.660254},
                               {5, -80254}};

TEST_CASE("passes_trap at any cut angle is tight against the safe width at a finer resolution", "[trap_check]") {
  // The direct test places C past every crossing of L + R with the width between samples where an unsafe
  // stretch can start, so at the default resolution it is as tight as the bounds of a sweep with 64 times
  // the directions: margins of 1e-6 (the default bounds are up to 1e-3 of the part wide).
  const Outline hexagon = make_outline(needle_hexagon, area_centroid(needle_hexagon));
  const double hexagon_alpha = 0.038968 * pi / 180, hexagon_phi = 44.979 * pi / 180;
  {
    const Width_bounds fine = Sweep_model(hexagon, {64 * 1440, 400}).safe_width(hexagon_alpha + pi / 2 - hexagon_phi, support);
    REQUIRE(fine.lower > 27806000);
    REQUIRE(fine.upper < 27807100);
    CHECK_FALSE(sweep_passes_trap(hexagon, hexagon_alpha, hexagon_phi, 27811774, support));
    CHECK(sweep_passes_trap(hexagon, hexagon_alpha, hexagon_phi, 0.9999 * fine.lower, support));
  }
  std::mt19937_64 rng(4468);
  std::vector<Outline> parts{hexagon, Outline{reviewer_star}};
  for (int i = 0; i < 15; ++i) parts.push_back(random_star(rng, 5 + int(rng() % 20)));
  for (int i = 0; i < 15; ++i) parts.push_back(random_comb(rng));
  int checked = 0;
  for (const Outline& part : parts) {
    const Sweep_model model(part), fine(part, {64 * 1440, 400});
    for (int i = 0; i < 8; ++i) {
      const double alpha = uniform(rng, -4, 4), phi = uniform(rng, 0.15, pi - 0.15);
      const Width_bounds f = fine.safe_width(alpha + pi / 2 - phi, support);
      INFO(describe(part) << " alpha " << alpha << " phi " << phi << " F in [" << f.lower << ", " << f.upper << "]");
      if (f.lower > 0.0) CHECK(model.passes_trap(alpha, phi, (1 - 1e-6) * f.lower, support));
      if (f.upper > 0.0) CHECK_FALSE(model.passes_trap(alpha, phi, (1 + 1e-6) * f.upper, support));
      ++checked;
    }
  }
  CHECK(checked == 256);
}

TEST_CASE("regression: passes_trap finds unsafe placements where L + R crosses the width between samples",
          "[trap_check][regression]") {
  // A review's cases. A pentagon whose F is set where two pieces of segments cross (the one holding the
  // staircase falls steeply, the next rises): the unsafe placements at a cut 3e-4 wider than F lay within
  // 2.3e-4 of travel, between evenly spaced steps 1.45e-3 apart, and were missed (at phi = 90 deg too).
  // Sweeps at 1440 * 1024 and 1440 * 4096 directions bracket its F in [0.58183419, 0.58183438].
  const Points pentagon = {{0.276, -0.182}, {1.475, -0.101}, {-0.004, 0.399}, {-0.432, 0.278}, {-0.735, -1.128}};
  const Outline part = make_outline(pentagon, area_centroid(pentagon));
  const double phi = 2.334, alpha = 1.693, alpha_at_90 = alpha + pi / 2 - phi;
  for (const double width : {0.5818346, 0.58184, 0.5819797}) {
    INFO("width " << width);
    CHECK_FALSE(sweep_passes_trap(part, alpha, phi, width, support));
    CHECK_FALSE(sweep_passes_trap(part, alpha_at_90, pi / 2, width, support));
  }
  CHECK(sweep_passes_trap(part, alpha, phi, 0.5818340, support));
  CHECK(sweep_passes_trap(part, alpha_at_90, pi / 2, 0.5818340, support));
  // A sliver 1.1 long and 1e-5 thick, F = 0.7810102071 at this cut: a first version of these placements put
  // one at the least L + R of a piece whose own segment held C there, to within the tolerance, and failed
  // cuts 2.3e-7 narrower than F.
  const Points sliver = {{0.312, -6.241511049932164e-07},  {0.364, 5.5248423278718577e-06},
                         {-0.272, 1.402072809827601e-06},  {-0.913, -1.0702563907086565e-06},
                         {-0.44, -1.8999826873778373e-06}, {1.103, -4.7268823961799451e-06}};
  const Outline thin = make_outline(sliver, area_centroid(sliver));
  for (const double width : {0.78101010, 0.78100940, 0.780})
    CHECK(sweep_passes_trap(thin, 0.097, 2.04, width, support));
  CHECK_FALSE(sweep_passes_trap(thin, 0.097, 2.04, 0.78101030, support));
}

TEST_CASE("regression: passes_trap under the physical rule finds unsafe placements shorter than a step",
          "[trap_check][regression]") {
  // A thin V (a review's generator). At width 1.41213935 the placement 1.04017297 is unsafe: an independent
  // 50-digit evaluation gives C outside the hull by 1.4e-7 rad there, in a stretch of about 1e-7 of travel that
  // ends where a vertex crosses the far cut line. Evenly spaced placements missed it, 400 of them and 400 *
  // 24,000 alike, and passed widths up to 5.5e-4 above the threshold, which lies in [1.4121392, 1.41213927]
  // (the same evaluation: safe near there by at least 1e-7 rad at the first, unsafe at the second).
  const Points v = {{0, -0.0026553435614342755},
                    {7.0333357333851181, -0.0026553435614342755},
                    {7.0333357333851181, 0},
                    {0.0026553435614342755, 0},
                    {0.21877148205983038, 4.8238183729754658},
                    {0.21346345584606369, 4.823937218148969},
                    {-0.0053080262137667165, -0.0025364983879311632}};
  const Outline part = make_outline(v, area_centroid(v));
  const double alpha = 5.2107830654363889, phi = 0.92709864642129425;
  for (const double width : {1.4129153740278022, 1.41213935, 1.41213927}) {
    INFO("width " << width);
    CHECK_FALSE(sweep_passes_trap(part, alpha, phi, width, physical));
  }
  for (const double width : {1.4121392, 1.41}) {
    INFO("width " << width);
    CHECK(sweep_passes_trap(part, alpha, phi, width, physical));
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

// ---- Sweep_model against the reference (the previous brute force) ------------------------------------------

namespace {

// A simple polygon star-shaped about a point other than C: rays from C may cross several edges, and C may lie
// outside P.
Outline random_off_center(std::mt19937_64& rng, int n) {
  Points points;
  for (int i = 0; i < n; ++i) {
    const double angle = 2 * pi * (i + 0.8 * unit(rng)) / n;
    const double radius = uniform(rng, 0.2, 1.5);
    points.push_back({radius * std::cos(angle), radius * std::sin(angle)});
  }
  const double r = uniform(rng, 0.0, 1.2), a = uniform(rng, 0, 2 * pi);
  return make_outline(points, {r * std::cos(a), r * std::sin(a)});
}

std::vector<Outline> test_parts(std::mt19937_64& rng) {
  Points band;
  for (int d = -100; d <= 100; d += 10) band.push_back({2 * std::cos(d * pi / 180), 2 * std::sin(d * pi / 180)});
  for (int d = 100; d >= -100; d -= 10) band.push_back({1.5 * std::cos(d * pi / 180), 1.5 * std::sin(d * pi / 180)});
  std::vector<Outline> parts = {
      make_outline({{-3, -1}, {3, -1}, {3, 1}, {-3, 1}}, {0, 0}),
      make_outline({{-1, -3}, {1, -3}, {0, 1}}, {0, 0}),
      make_outline(fork_points, {0, 0}),
      make_outline(fork_points, {2, 0}),
      make_outline(band, {0, 0}),
      make_outline({{-3, -1}, {3, -1}, {3, 3}, {2, 3}, {2, 0}, {-2, 0}, {-2, 3}, {-3, 3}}, {0, 3}),  // radial edges
      make_outline({{0, 0}, {4, 0}, {0, 4}}, {0, 0}),  // C at a vertex
  };
  for (int i = 0; i < 8; ++i) parts.push_back(random_star(rng, 3 + int(rng() % 30)));
  for (int i = 0; i < 5; ++i) parts.push_back(random_convex(rng, 3 + int(rng() % 12)));
  for (int i = 0; i < 8; ++i) parts.push_back(random_off_center(rng, 5 + int(rng() % 30)));
  return parts;
}

double part_size(const Outline& o) {
  double s = 0.0;
  for (const auto& v : o.vertices) s = std::max(s, std::hypot(v[0], v[1]));
  return s;
}

}  // namespace

TEST_CASE("Sweep_model::reach equals ray casting against every edge", "[trap_check][model]") {
  std::mt19937_64 rng(515);
  for (const Outline& part : test_parts(rng)) {
    const Sweep_model model(part);
    const double size = part_size(part);
    // Exactly on every vertex direction, and random directions (the radial function jumps at vertex
    // directions, where the reference's edge tolerance catches vertices within about 1e-12 of the ray: a
    // direction a few ulps beside a tip is compared nowhere).
    std::vector<double> thetas, vertex_thetas;
    for (const auto& v : part.vertices)
      if (v[0] != 0.0 || v[1] != 0.0) vertex_thetas.push_back(std::atan2(v[1], v[0]));
    thetas = vertex_thetas;
    for (int i = 0; i < 200; ++i) {
      const double theta = uniform(rng, -4.0, 4.0);
      bool near = false;
      for (double t : vertex_thetas) near = near || std::abs(std::remainder(theta - t, 2 * pi)) < 1e-9;
      if (!near) thetas.push_back(theta);
    }
    for (double theta : thetas) {
      const double expected = legacy::ray_reach(part.vertices, {std::cos(theta), std::sin(theta)});
      INFO(describe(part) << " theta " << theta);
      CHECK(model.reach(theta) == Approx(expected).margin(1e-9 * size));
    }
  }
  // Hand values: C at the right-angle vertex of the triangle (0,0), (4,0), (0,4).
  const Sweep_model corner(make_outline({{0, 0}, {4, 0}, {0, 4}}, {0, 0}));
  CHECK(corner.reach(0.0) == Approx(4.0));
  CHECK(corner.reach(pi / 2) == Approx(4.0));
  CHECK(corner.reach(pi / 4) == Approx(2 * std::sqrt(2.0)));
  CHECK(corner.reach(0.3) == Approx(4 / (std::cos(0.3) + std::sin(0.3))));
  CHECK(corner.reach(pi) == 0.0);
  CHECK(corner.reach(-pi / 4) == 0.0);
  CHECK(corner.reach(2 * pi + 0.3) == Approx(corner.reach(0.3)));
}

TEST_CASE("Sweep_model bounds equal the reference's where both sample the same lines", "[trap_check][model]") {
  // With an even number of directions and alpha a multiple of pi / directions, the reference's evenly spaced
  // track-frame directions and the model's part-frame lines are the same lines; both add every vertex
  // direction. The support bounds then agree to rounding. The physical rule samples the same t in any
  // orientation: the bounds agree to the bisection tolerance.
  std::mt19937_64 rng(616);
  const Sweep_resolution resolution{360, 100};
  for (const Outline& part : test_parts(rng)) {
    const Sweep_model model(part, resolution);
    const double size = part_size(part);
    CHECK(model.sampled_lines() >= std::size_t(resolution.directions));
    for (double alpha : {0.0, pi / 2, 7 * pi / 360, -pi}) {
      const Width_bounds a = model.safe_width(alpha, support);
      const Width_bounds b = legacy::safe_width(part, alpha, support, resolution);
      INFO(describe(part) << " alpha " << alpha << " model [" << a.lower << ", " << a.upper << "] reference ["
                          << b.lower << ", " << b.upper << "]");
      CHECK(a.lower == Approx(b.lower).margin(1e-9 * size));
      CHECK(a.upper == Approx(b.upper).margin(1e-9 * size));
    }
    for (int i = 0; i < 3; ++i) {
      const double alpha = uniform(rng, -4, 4);
      const Width_bounds a = model.safe_width(alpha, physical);
      const Width_bounds b = legacy::safe_width(part, alpha, physical, resolution);
      INFO(describe(part) << " alpha " << alpha << " model [" << a.lower << ", " << a.upper << "] reference ["
                          << b.lower << ", " << b.upper << "]");
      CHECK(a.lower == Approx(b.lower).margin(1e-9 * size));
      CHECK(a.upper == Approx(b.upper).margin(1e-9 * size));
    }
  }
}

TEST_CASE("Sweep_model and the reference bracket the same widest gap at any orientation", "[trap_check][model]") {
  std::mt19937_64 rng(717);
  for (const Outline& part : test_parts(rng)) {
    const Sweep_model model(part);
    const double size = part_size(part);
    for (int i = 0; i < 4; ++i) {
      const double alpha = uniform(rng, -4, 4);
      for (Safety_rule rule : {support, physical}) {
        const Width_bounds a = model.safe_width(alpha, rule);
        const Width_bounds b = legacy::safe_width(part, alpha, rule);
        INFO(describe(part) << " alpha " << alpha << " rule " << int(rule) << " model [" << a.lower << ", "
                            << a.upper << "] reference [" << b.lower << ", " << b.upper << "]");
        CHECK(a.lower <= a.upper);
        CHECK(overlap(a, b, 1e-9 * size));
        // As tight as the reference up to one direction step's worth (the lines are placed differently).
        CHECK(a.upper - a.lower <= (b.upper - b.lower) + 0.01 * size);
      }
    }
  }
}

TEST_CASE("Sweep_model::passes_trap agrees with the reference direct sweep", "[trap_check][model]") {
  // Widths on both sides of the widest gap F(alpha + 90 deg - phi), and random ones: the model's test (frame
  // of the cut normal, profile / radial table) and the reference's (track frame, clipping, ray casting) take
  // the same placements and must give the same answer.
  std::mt19937_64 rng(818);
  const Sweep_resolution resolution{360, 120};
  int disagreements = 0, total = 0;
  for (const Outline& part : test_parts(rng)) {
    const Sweep_model model(part, resolution);
    for (int i = 0; i < 3; ++i) {
      const double alpha = uniform(rng, -4, 4), phi = uniform(rng, 0.2, 2.9);
      for (Safety_rule rule : {support, physical}) {
        const Width_bounds f = model.safe_width(alpha + pi / 2 - phi, rule);
        std::vector<double> widths = {0.5 * f.lower, 0.95 * f.lower, 1.05 * f.upper, 1.5 * f.upper,
                                      uniform(rng, 0, 2 * part_size(part))};
        for (double width : widths) {
          const bool a = model.passes_trap(alpha, phi, width, rule);
          const bool b = legacy::passes_trap(part, alpha, phi, width, rule, resolution);
          INFO(describe(part) << " alpha " << alpha << " phi " << phi << " width " << width << " rule " << int(rule)
                              << " F in [" << f.lower << ", " << f.upper << "]");
          CHECK(a == b);
          ++total;
          disagreements += a != b;
        }
      }
    }
  }
  INFO(disagreements << " of " << total);
  CHECK(disagreements == 0);
}

TEST_CASE("one Sweep_model brackets the hand values at every orientation", "[trap_check][model]") {
  // The rectangle of "rectangle centred on C" (F = 3 |cos alpha| + |sin alpha|) and the equilateral triangle
  // (F = sqrt(3)/2 at alpha = 0 mod 60 deg, 1/2 at 30 deg mod 60), each with one model for all queries.
  const Sweep_model rectangle(make_outline({{-3, -1}, {3, -1}, {3, 1}, {-3, 1}}, {0, 0}));
  for (int k = 0; k < 48; ++k) {
    const double alpha = k * pi / 24 + 0.01;
    const double expected = 3 * std::abs(std::cos(alpha)) + std::abs(std::sin(alpha));
    for (Safety_rule rule : {support, physical}) {
      INFO("alpha " << alpha << " rule " << int(rule));
      const Width_bounds f = rectangle.safe_width(alpha, rule);
      CHECK(f.lower <= expected + 1e-12);
      CHECK(f.upper >= expected - 1e-12);
      CHECK(f.upper - f.lower <= 1e-9);
      CHECK(rectangle.passes_trap(alpha, pi / 2, 0.98 * expected, rule));
      CHECK_FALSE(rectangle.passes_trap(alpha, pi / 2, 1.02 * expected, rule));
    }
  }
  const double h = std::sqrt(3.0) / 2;
  const Sweep_model triangle(make_outline({{0, 1}, {-h, -0.5}, {h, -0.5}}, {0, 0}));
  for (int k = -6; k <= 6; ++k)
    for (Safety_rule rule : {support, physical}) {
      const double value = k % 2 == 0 ? h : 0.5;
      const Width_bounds f = triangle.safe_width(k * pi / 6, rule);
      INFO("k " << k << " rule " << int(rule));
      CHECK(f.lower <= value + 1e-12);
      CHECK(f.upper >= value - 1e-12);
      CHECK(f.upper - f.lower <= 1e-9);
    }
}

TEST_CASE("the free functions answer as a fresh Sweep_model does", "[trap_check][model]") {
  // They reuse the thread's last model while the outline and resolution are unchanged: alternate two parts
  // and two resolutions, compare with fresh models exactly.
  std::mt19937_64 rng(919);
  const Outline a = random_star(rng, 12), b = random_off_center(rng, 15);
  const Sweep_resolution coarse{90, 40};
  for (int round = 0; round < 3; ++round)
    for (const Outline* part : {&a, &b, &a})
      for (const Sweep_resolution& resolution : {Sweep_resolution{}, coarse}) {
        const Sweep_model fresh(*part, resolution);
        const double alpha = uniform(rng, -4, 4), phi = uniform(rng, 0.2, 2.9);
        for (Safety_rule rule : {support, physical}) {
          const Width_bounds x = sweep_safe_width(*part, alpha, rule, resolution);
          const Width_bounds y = fresh.safe_width(alpha, rule);
          CHECK(x.lower == y.lower);
          CHECK(x.upper == y.upper);
          const double width = uniform(rng, 0.0, 1.5) * y.upper;
          CHECK(sweep_passes_trap(*part, alpha, phi, width, rule, resolution) ==
                fresh.passes_trap(alpha, phi, width, rule));
        }
      }
  // A bad outline after a good one still throws (nothing stale is used).
  CHECK_THROWS_AS(sweep_safe_width(Outline{{{0, 0}, {1, 0}, {NAN, 1}}}, 0.0, support), std::invalid_argument);
  CHECK_THROWS_AS(Sweep_model(a, Sweep_resolution{3, 400}), std::invalid_argument);
  const Sweep_model model(a);
  CHECK_THROWS_AS(model.safe_width(NAN, support), std::invalid_argument);
  CHECK_THROWS_AS(model.passes_trap(0.0, pi, 1.0, support), std::invalid_argument);
  CHECK_THROWS_AS(model.passes_trap(0.0, 1.0, -1.0, physical), std::invalid_argument);
  CHECK(model.passes_trap(0.0, 1.0, 0.0, physical));
}

TEST_CASE("Sweep_model on larger parts agrees with the reference", "[trap_check][model]") {
  // 1500 vertices: a spiky star (rays cross one edge each) and an off-centre star (several).
  std::mt19937_64 rng(1001);
  for (const Outline& part : {random_star(rng, 1500), random_off_center(rng, 1500)}) {
    const Sweep_model model(part);
    const double size = part_size(part);
    for (double alpha : {0.0, 1.3}) {
      const Width_bounds a = model.safe_width(alpha, support);
      const Width_bounds b = legacy::safe_width(part, alpha, support);
      INFO("alpha " << alpha << " model [" << a.lower << ", " << a.upper << "] reference [" << b.lower << ", "
                    << b.upper << "]");
      CHECK(overlap(a, b, 1e-9 * size));
      if (alpha == 0.0) {  // the same lines (1440 directions, alpha = 0)
        CHECK(a.lower == Approx(b.lower).margin(1e-9 * size));
        CHECK(a.upper == Approx(b.upper).margin(1e-9 * size));
      }
      const Width_bounds p = model.safe_width(alpha, physical);
      const Width_bounds q = legacy::safe_width(part, alpha, physical);
      CHECK(p.lower == Approx(q.lower).margin(1e-9 * size));
      CHECK(p.upper == Approx(q.upper).margin(1e-9 * size));
      for (double factor : {0.9, 1.1}) {
        const double phi = 1.0, g = factor * (factor < 1 ? a.lower : a.upper);
        const Width_bounds f = model.safe_width(alpha + pi / 2 - phi, support);
        const double width = factor * (factor < 1 ? f.lower : f.upper);
        (void)g;
        CHECK(model.passes_trap(alpha, phi, width, support) == legacy::passes_trap(part, alpha, phi, width, support));
        CHECK(model.passes_trap(alpha, phi, width, physical) == legacy::passes_trap(part, alpha, phi, width, physical));
      }
    }
  }
}
