// Brute-force safety checker for guillotine traps; see safety_sweep.h for the
// model, the bounds and their guarantees.

#include "trap/safety_sweep.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

namespace partfeed::trap_check {

namespace {

using Vec = std::array<double, 2>;

constexpr double pi = 3.14159265358979323846;
constexpr double edge_parameter_tolerance = 1e-12;  // rays through vertices meet the edges there
constexpr double parallel_tolerance = 1e-14;        // |u x d| <= this * |d|: ray parallel to edge
constexpr double vertex_direction_gap = 1e-9;       // evenly spaced directions this close to a vertex are dropped
constexpr double relative_length_tolerance = 1e-12; // of the part's size
constexpr double angle_tolerance = 1e-12;           // radians
constexpr double bisection_relative_tolerance = 1e-10;
constexpr double refinement_min_width = 1e-11;      // radians
constexpr int max_resolution = 10'000'000;

double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1]; }
double cross(const Vec& a, const Vec& b) { return a[0] * b[1] - a[1] * b[0]; }
double norm(const Vec& a) { return std::hypot(a[0], a[1]); }
Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1]}; }
Vec scaled(const Vec& a, double k) { return {a[0] * k, a[1] * k}; }
Vec neg(const Vec& a) { return {-a[0], -a[1]}; }

void validate(const Outline& outline) {
  if (outline.vertices.size() < 3) throw std::invalid_argument("trap_check: an outline needs at least 3 vertices");
  double scale = 0.0;
  for (const Vec& v : outline.vertices) {
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]))
      throw std::invalid_argument("trap_check: outline coordinates must be finite");
    scale = std::max(scale, norm(v));
  }
  if (!(scale > 0.0)) throw std::invalid_argument("trap_check: every outline vertex is at the origin");
}

void validate(const Sweep_resolution& resolution) {
  if (resolution.directions < 4 || resolution.directions > max_resolution)
    throw std::invalid_argument("trap_check: directions must be in [4, 10^7], got " +
                                std::to_string(resolution.directions));
  if (resolution.placements < 2 || resolution.placements > max_resolution)
    throw std::invalid_argument("trap_check: placements must be in [2, 10^7], got " +
                                std::to_string(resolution.placements));
}

// The outline turned by alpha about C (the origin): C-relative track-frame coordinates.
std::vector<Vec> rotated(const Outline& outline, double alpha) {
  const double c = std::cos(alpha), s = std::sin(alpha);
  std::vector<Vec> result;
  result.reserve(outline.vertices.size());
  for (const Vec& v : outline.vertices) result.push_back({c * v[0] - s * v[1], s * v[0] + c * v[1]});
  return result;
}

double size_of(const std::vector<Vec>& points) {
  double scale = 0.0;
  for (const Vec& p : points) scale = std::max(scale, norm(p));
  return scale;
}

// Distance from the origin (C) to the farthest boundary point of the polygon on the ray in unit
// direction u; 0 when the ray meets the polygon nowhere (that end of the support segment is C).
double ray_reach(const std::vector<Vec>& polygon, const Vec& u) {
  double best = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec& p = polygon[i];
    const Vec d = sub(polygon[(i + 1) % n], p);
    const double denominator = cross(u, d);
    // Parallel edges are skipped: an edge lying on the ray has its end points caught by the
    // neighbouring, non-parallel edges (consecutive edges of a simple polygon are not both on the ray
    // with nothing else at their far end).
    if (std::abs(denominator) <= parallel_tolerance * norm(d)) continue;
    const double lambda = cross(p, u) / denominator;  // p + lambda d = s u
    if (lambda < -edge_parameter_tolerance || lambda > 1.0 + edge_parameter_tolerance) continue;
    const double s = cross(p, d) / denominator;
    best = std::max(best, s);
  }
  return best;
}

// A sampled support direction, parametrised by its angle delta from the normal m (delta in [-pi/2, pi/2],
// so <u, m> = cos delta >= 0): the support segment's end ahead is at distance `ahead` along m from C, the
// end behind at distance `behind`.
struct Direction_sample {
  double delta;
  double behind;  // L
  double ahead;   // R
};

struct Frame {
  Vec m;       // unit normal of the cut lines, pointing forward (the x axis for gap traps)
  Vec across;  // m turned by +90 degrees
};

Direction_sample evaluate(const std::vector<Vec>& polygon, const Frame& frame, double delta, const Vec& u) {
  const double k = std::max(0.0, dot(u, frame.m));
  return {delta, ray_reach(polygon, neg(u)) * k, ray_reach(polygon, u) * k};
}

Vec direction_at(const Frame& frame, double delta) {
  if (delta <= -pi / 2) return neg(frame.across);
  if (delta >= pi / 2) return frame.across;
  const double c = std::cos(delta), s = std::sin(delta);
  return {c * frame.m[0] + s * frame.across[0], c * frame.m[1] + s * frame.across[1]};
}

// Evenly spaced directions over the half turn around m, plus the direction of every vertex (or of its
// antipode, whichever points forward), sorted by angle. No vertex direction lies strictly between two
// consecutive samples.
std::vector<Direction_sample> sample_directions(const std::vector<Vec>& polygon, const Frame& frame,
                                                int directions) {
  const double scale = size_of(polygon);
  std::vector<std::pair<double, Vec>> events;
  for (const Vec& p : polygon) {
    const double r = norm(p);
    if (r <= relative_length_tolerance * scale) continue;  // a vertex at C has no direction
    Vec u = scaled(p, 1.0 / r);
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
    const bool near_event = (it != event_angles.end() && *it - delta < vertex_direction_gap) ||
                            (it != event_angles.begin() && delta - *(it - 1) < vertex_direction_gap);
    if (!near_event) all.emplace_back(delta, direction_at(frame, delta));
  }
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });

  std::vector<Direction_sample> samples;
  samples.reserve(all.size());
  for (const auto& [delta, u] : all) samples.push_back(evaluate(polygon, frame, delta, u));
  return samples;
}

// ---- Physical rule ------------------------------------------------------------

// Is the origin in the convex hull of the points? By the largest angular gap around the origin (the
// origin is outside iff all points lie in an open half-plane, i.e. some gap exceeds pi).
bool origin_in_hull(const std::vector<Vec>& points, double length_tolerance) {
  std::vector<double> angles;
  angles.reserve(points.size());
  for (const Vec& p : points) {
    if (norm(p) <= length_tolerance) return true;
    angles.push_back(std::atan2(p[1], p[0]));
  }
  if (angles.size() < 2) return false;
  std::sort(angles.begin(), angles.end());
  double largest_gap = 2 * pi - (angles.back() - angles.front());
  for (std::size_t i = 0; i + 1 < angles.size(); ++i) largest_gap = std::max(largest_gap, angles[i + 1] - angles[i]);
  return largest_gap <= pi + angle_tolerance;
}

// Appends the vertices with <p, m> <= level and the points where edges cross <p, m> = level (side = -1),
// or the vertices with <p, m> >= level and the same crossings (side = +1): the points whose convex hull is
// that of the polygon clipped to the half-plane.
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

// Axis-aligned physical test used by sweep_safe_width: the near cut line at x = -t, the far one at x = s
// (C at the origin). The hull of A (x <= -t) and B (x >= s) meets the line x = 0 in the interval of the
// crossings of segments ab; segment ab passes above (below) C iff sigma_a + sigma_b >= 0 (<= 0), with
// sigma_a = atan2(a_y, -a_x), sigma_b = atan2(b_y, b_x) the elevations seen from C.
bool physical_safe_axis(const std::vector<Vec>& polygon, double t, double s, double length_tolerance) {
  std::vector<Vec> behind, ahead;
  clip_points(polygon, {1.0, 0.0}, -t, -1, behind);
  clip_points(polygon, {1.0, 0.0}, s, +1, ahead);
  if (behind.empty() || ahead.empty()) return false;
  double max_a = -pi, min_a = pi, max_b = -pi, min_b = pi;
  for (const Vec& a : behind) {
    if (norm(a) <= length_tolerance) return true;
    const double sigma = std::atan2(a[1], -a[0]);
    max_a = std::max(max_a, sigma);
    min_a = std::min(min_a, sigma);
  }
  for (const Vec& b : ahead) {
    if (norm(b) <= length_tolerance) return true;
    const double sigma = std::atan2(b[1], b[0]);
    max_b = std::max(max_b, sigma);
    min_b = std::min(min_b, sigma);
  }
  return max_a + max_b >= -angle_tolerance && min_a + min_b <= angle_tolerance;
}

Width_bounds physical_width(const std::vector<Vec>& polygon, int placements) {
  const double scale = size_of(polygon);
  const double tolerance = relative_length_tolerance * scale;
  double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x;
  for (const Vec& p : polygon) {
    min_x = std::min(min_x, p[0]);
    max_x = std::max(max_x, p[0]);
  }
  const double behind_extent = -min_x, ahead_extent = max_x;
  if (!(behind_extent > 0.0) || !(ahead_extent > 0.0)) return {0.0, 0.0};  // falls at once

  std::vector<double> ts;
  for (int k = 0; k <= placements; ++k) ts.push_back(k == placements ? behind_extent : behind_extent * k / placements);
  for (const Vec& p : polygon)
    if (p[0] < 0.0) ts.push_back(-p[0]);
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());

  std::vector<std::array<double, 2>> lower_pairs, upper_pairs;
  double previous_high = ahead_extent;  // S(t) <= extent ahead
  for (std::size_t k = 0; k < ts.size(); ++k) {
    const double t = ts[k];
    double low, high;
    if (!physical_safe_axis(polygon, t, 0.0, tolerance)) {
      low = high = 0.0;  // unsafe for every gap at this t and beyond: neutral pair
    } else if (physical_safe_axis(polygon, t, ahead_extent, tolerance)) {
      low = high = ahead_extent;
    } else {
      low = 0.0;
      high = ahead_extent;
      for (int i = 0; i < 200 && high - low > bisection_relative_tolerance * scale; ++i) {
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

// ---- Support-segment rule -------------------------------------------------------

Width_bounds support_width(const std::vector<Vec>& polygon, int directions) {
  const Frame frame{{1.0, 0.0}, {0.0, 1.0}};
  const std::vector<Direction_sample> samples = sample_directions(polygon, frame, directions);
  std::vector<std::array<double, 2>> lower_pairs, upper_pairs;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    lower_pairs.push_back({samples[i].behind, samples[i].ahead});
    if (i + 1 < samples.size())
      upper_pairs.push_back({std::max(samples[i].behind, samples[i + 1].behind),
                             std::max(samples[i].ahead, samples[i + 1].ahead)});
  }
  return {widest_gap_of_pairs(lower_pairs), widest_gap_of_pairs(upper_pairs)};
}

// Is some support segment active: an end at least `need_behind` behind C and the other at least
// `need_ahead` ahead (along m)? Samples first, then bisection inside every pair of consecutive samples
// whose corner is active (between samples each end moves monotonically along one edge).
bool support_active(const std::vector<Vec>& polygon, const Frame& frame, const std::vector<Direction_sample>& samples,
                    double need_behind, double need_ahead, double tolerance) {
  const auto active = [&](double behind, double ahead) {
    return behind >= need_behind - tolerance && ahead >= need_ahead - tolerance;
  };
  for (const Direction_sample& s : samples)
    if (active(s.behind, s.ahead)) return true;
  struct Interval {
    Direction_sample a, b;
  };
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
    const Direction_sample& a = samples[i];
    const Direction_sample& b = samples[i + 1];
    if (!active(std::max(a.behind, b.behind), std::max(a.ahead, b.ahead))) continue;
    std::vector<Interval> stack{{a, b}};
    int evaluations = 0;
    while (!stack.empty() && evaluations < 4000) {
      const Interval piece = stack.back();
      stack.pop_back();
      if (piece.b.delta - piece.a.delta < refinement_min_width) continue;
      const double delta = 0.5 * (piece.a.delta + piece.b.delta);
      const Direction_sample mid = evaluate(polygon, frame, delta, direction_at(frame, delta));
      ++evaluations;
      if (active(mid.behind, mid.ahead)) return true;
      if (active(std::max(piece.a.behind, mid.behind), std::max(piece.a.ahead, mid.ahead)))
        stack.push_back({piece.a, mid});
      if (active(std::max(mid.behind, piece.b.behind), std::max(mid.ahead, piece.b.ahead)))
        stack.push_back({mid, piece.b});
    }
  }
  return false;
}

}  // namespace

double widest_gap_of_pairs(std::vector<std::array<double, 2>> pairs) {
  if (pairs.empty()) return 0.0;
  for (auto& p : pairs) {
    p[0] = std::max(0.0, p[0]);
    p[1] = std::max(0.0, p[1]);
  }
  std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; });
  std::vector<double> suffix_max(pairs.size() + 1, 0.0);
  for (std::size_t i = pairs.size(); i-- > 0;) suffix_max[i] = std::max(suffix_max[i + 1], pairs[i][1]);
  double best = pairs.back()[0];  // x just beyond the largest L: nothing is safe there
  double previous_level = 0.0;
  std::size_t i = 0;
  while (i < pairs.size()) {
    const double level = pairs[i][0];
    // On (previous_level, level] the largest R with L >= x is suffix_max[i]; the infimum of x + M(x)
    // there is approached at x -> previous_level.
    best = std::min(best, previous_level + suffix_max[i]);
    while (i < pairs.size() && pairs[i][0] == level) ++i;
    previous_level = level;
  }
  return best;
}

Width_bounds sweep_safe_width(const Outline& outline, double alpha_radians, Safety_rule rule,
                              const Sweep_resolution& resolution) {
  validate(outline);
  validate(resolution);
  if (!std::isfinite(alpha_radians)) throw std::invalid_argument("trap_check: alpha must be finite");
  const std::vector<Vec> polygon = rotated(outline, alpha_radians);
  const Width_bounds raw = rule == Safety_rule::support_segment ? support_width(polygon, resolution.directions)
                                                                 : physical_width(polygon, resolution.placements);
  const double pad = relative_length_tolerance * size_of(polygon);
  return {std::max(0.0, raw.lower - pad), raw.upper + pad};
}

bool sweep_passes_trap(const Outline& outline, double alpha_radians, double phi_radians, double width,
                       Safety_rule rule, const Sweep_resolution& resolution) {
  validate(outline);
  validate(resolution);
  if (!std::isfinite(alpha_radians)) throw std::invalid_argument("trap_check: alpha must be finite");
  if (!(phi_radians > 0.0 && phi_radians < pi)) throw std::invalid_argument("trap_check: phi must be in (0, pi)");
  if (!(width >= 0.0) || !std::isfinite(width)) throw std::invalid_argument("trap_check: width must be >= 0");
  if (width == 0.0) return true;

  // Track frame, C-relative: the part turned by alpha. The cut lies between <p, m> = 0 and <p, m> = width.
  const std::vector<Vec> shape = rotated(outline, alpha_radians);
  const double scale = size_of(shape);
  const double tolerance = relative_length_tolerance * scale;
  const Frame frame{{std::sin(phi_radians), -std::cos(phi_radians)}, {std::cos(phi_radians), std::sin(phi_radians)}};
  double min_y = std::numeric_limits<double>::infinity();
  for (const Vec& p : shape) min_y = std::min(min_y, p[1]);
  const double center_y = -min_y;  // resting against the outer wall y = 0

  std::vector<Direction_sample> samples;
  if (rule == Safety_rule::support_segment) samples = sample_directions(shape, frame, resolution.directions);

  std::vector<Vec> world(shape.size()), clipped;
  for (int k = 0; k <= resolution.placements; ++k) {
    // C at (x, center_y) with <C, m> = offset: steps of equal length along +x.
    const double offset = k == resolution.placements ? width : width * k / resolution.placements;
    const double center_x = (offset - center_y * frame.m[1]) / frame.m[0];
    const Vec center{center_x, center_y};
    const double c_m = dot(center, frame.m);  // == offset up to rounding
    bool safe;
    if (rule == Safety_rule::support_segment) {
      // An end point q is on the track behind iff <q, m> <= 0, i.e. it lies c_m behind C along m;
      // ahead iff <q, m> >= width.
      safe = support_active(shape, frame, samples, c_m, width - c_m, tolerance);
    } else {
      for (std::size_t i = 0; i < shape.size(); ++i) world[i] = {shape[i][0] + center[0], shape[i][1] + center[1]};
      clipped.clear();
      clip_points(world, frame.m, 0.0, -1, clipped);
      const bool any_behind = !clipped.empty();
      const std::size_t behind_count = clipped.size();
      clip_points(world, frame.m, width, +1, clipped);
      const bool any_ahead = clipped.size() > behind_count;
      for (Vec& p : clipped) p = sub(p, center);
      safe = any_behind && any_ahead && origin_in_hull(clipped, tolerance);
    }
    if (!safe) return false;
  }
  return true;
}

Outline make_outline(const std::vector<std::array<double, 2>>& points, std::array<double, 2> center_of_mass) {
  Outline outline;
  for (const Vec& p : points) {
    const Vec q = sub(p, center_of_mass);
    if (outline.vertices.empty() || outline.vertices.back() != q) outline.vertices.push_back(q);
  }
  while (outline.vertices.size() > 1 && outline.vertices.front() == outline.vertices.back()) outline.vertices.pop_back();
  double twice_area = 0.0;
  const std::size_t n = outline.vertices.size();
  for (std::size_t i = 0; i < n; ++i) twice_area += cross(outline.vertices[i], outline.vertices[(i + 1) % n]);
  if (twice_area < 0.0) std::reverse(outline.vertices.begin(), outline.vertices.end());
  return outline;
}

std::array<double, 2> area_centroid(const std::vector<std::array<double, 2>>& points) {
  if (points.size() < 3) throw std::invalid_argument("trap_check: a polygon needs at least 3 vertices");
  // Relative to the first point, for accuracy.
  const Vec origin = points.front();
  double twice_area = 0.0, cx = 0.0, cy = 0.0;
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec p = sub(points[i], origin), q = sub(points[(i + 1) % n], origin);
    const double c = cross(p, q);
    twice_area += c;
    cx += (p[0] + q[0]) * c;
    cy += (p[1] + q[1]) * c;
  }
  if (twice_area == 0.0) throw std::invalid_argument("trap_check: zero-area polygon");
  return {origin[0] + cx / (3.0 * twice_area), origin[1] + cy / (3.0 * twice_area)};
}

}  // namespace partfeed::trap_check
