// Property tests of the push function and the exact angle types.
//
// Each random part is checked three ways:
// - against Push_oracle (push_oracle.h), a brute-force sampled radius
//   function in doubles with analytic refinement, written from MODEL.md
//   section 2 alone;
// - against a small exact reference written here from the same section
//   (stable edges: foot of the perpendicular strictly inside; maxima: vertex
//   direction strictly inside its normal cone), with its own hull;
// - by exact metamorphic relations (reversal, rotation, translation, ...).
// Every failure message carries the seed of the part: rebuild it with
// `Rng rng(seed)` and the generator named in the message.

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "partfeed/arc.h"
#include "partfeed/convex_hull.h"
#include "partfeed/direction.h"
#include "partfeed/errors.h"
#include "partfeed/part.h"
#include "partfeed/push_function.h"
#include "partfeed/rational.h"
#include "push_oracle.h"
#include "support/random_parts.h"

using namespace partfeed;
using namespace partfeed::test;

namespace {

constexpr double pi = 3.141592653589793238462643383279;
constexpr double degrees_per_radian = 180.0 / pi;
constexpr std::size_t oracle_samples = std::size_t{1} << 16;
// Refined oracle angles come from exact vertex differences rounded once to
// doubles, then atan2: about 1e-14 degrees. The library reports degrees()
// from exact directions. 1e-7 degrees leaves a wide margin for both.
constexpr double angle_tolerance_degrees = 1e-7;

// Seeds: a fixed base, the family and the index, mixed by splitmix64 so that
// neighbouring indices give unrelated streams.
std::uint64_t seed_for(std::uint64_t family, std::uint64_t index) {
  std::uint64_t z = 0x5eed0f9a27c0ffeeULL + family * 0x9E3779B97F4A7C15ULL + index * 0xD1B54A32D192ED03ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::string to_string(const Rational& r) { return r.get_str(); }

std::string to_string(const Rational_point& p) { return "(" + to_string(p.x) + ", " + to_string(p.y) + ")"; }

std::string to_string(const std::vector<Rational_point>& points) {
  std::string s = "[";
  for (std::size_t i = 0; i < points.size(); ++i) s += (i ? ", " : "") + to_string(points[i]);
  return s + "]";
}

Rational_point operator-(const Rational_point& a, const Rational_point& b) { return {a.x - b.x, a.y - b.y}; }
Rational dot(const Rational_point& a, const Rational_point& b) { return a.x * b.x + a.y * b.y; }
Rational cross(const Rational_point& a, const Rational_point& b) { return a.x * b.y - a.y * b.x; }

Rational_point vector_of(const Direction& d) { return {d.x(), d.y()}; }
Direction direction_of(const Rational_point& v) { return Direction(v.x, v.y); }

// Same direction: parallel and pointing the same way (exact).
bool same_direction(const Rational_point& a, const Rational_point& b) {
  return sgn(cross(a, b)) == 0 && sgn(dot(a, b)) > 0;
}

// Angle of an exact vector in degrees in [0, 360), to about 1e-14 degrees.
double angle_degrees(const Rational_point& v) {
  double a = std::atan2(v.y.get_d(), v.x.get_d()) * degrees_per_radian;
  if (a < 0) a += 360;
  if (a >= 360) a -= 360;
  return a;
}

double degrees_difference(double a, double b) {  // in (-180, 180]
  double d = std::fmod(a - b, 360.0);
  if (d <= -180) d += 360;
  if (d > 180) d -= 360;
  return d;
}

// Counter-clockwise extent from angle a to angle b (degrees), in (0, 360].
double ccw_degrees(double a, double b) {
  const double d = degrees_difference(b, a);
  return d <= 0 ? d + 360 : d;
}

// The angle of v relative to `from` (v times the conjugate of `from`).
Rational_point relative(const Rational_point& v, const Rational_point& from) {
  return {v.x * from.x + v.y * from.y, v.y * from.x - v.x * from.y};
}

// Own exact "x in the open counter-clockwise arc (from, to)"; from == to
// means the circle minus that point.
bool strictly_between(const Rational_point& from, const Rational_point& x, const Rational_point& to) {
  const Rational_point zero{1, 0};
  const Rational_point rx = relative(x, from);
  const Rational_point rt = relative(to, from);
  if (compare_angles(rx, zero) == 0) return false;
  if (compare_angles(rt, zero) == 0) return true;
  return compare_angles(rx, rt) < 0;
}

// A turn far smaller than any angle between two distinct directions of the
// parts generated here (their coordinates have at most a few hundred bits).
const Direction& tiny_turn() {
  static const Direction turn = [] {
    mpz_class big;
    mpz_ui_pow_ui(big.get_mpz_t(), 10, 200);
    return Direction(Rational(1), Rational(mpz_class(1), big));
  }();
  return turn;
}

// ---- Exact reference push structure (MODEL.md section 2) -----------------------

struct Exact_structure {
  std::vector<Rational_point> hull;
  std::vector<Rational_point> normals;  // stable contact normals, sorted by angle in [0, 360)
  std::vector<Rational_point> maxima;   // sorted by angle in [0, 360)
  std::vector<Rational_point> edge_begin, edge_end;  // of each stable normal
};

Exact_structure exact_structure(const std::vector<Rational_point>& outline, const Rational_point& com) {
  Exact_structure s;
  s.hull = simple_convex_hull(outline);
  const std::size_t n = s.hull.size();
  struct Stable {
    Rational_point normal, begin, end;
  };
  std::vector<Stable> stable;
  for (std::size_t i = 0; i < n; ++i) {
    const Rational_point& b = s.hull[i];
    const Rational_point& e = s.hull[(i + 1) % n];
    const Rational_point edge = e - b;
    const Rational t = dot(com - b, edge);
    if (sgn(t) > 0 && t < dot(edge, edge)) stable.push_back({{edge.y, -edge.x}, b, e});
    const Rational_point& prev = s.hull[(i + n - 1) % n];
    const Rational_point in = b - prev;
    const Rational_point normal_in{in.y, -in.x};
    const Rational_point normal_out{edge.y, -edge.x};
    const Rational_point to_vertex = b - com;
    if (strictly_between(normal_in, to_vertex, normal_out)) s.maxima.push_back(to_vertex);
  }
  std::sort(stable.begin(), stable.end(),
            [](const Stable& p, const Stable& q) { return compare_angles(p.normal, q.normal) < 0; });
  for (const Stable& st : stable) {
    s.normals.push_back(st.normal);
    s.edge_begin.push_back(st.begin);
    s.edge_end.push_back(st.end);
  }
  std::sort(s.maxima.begin(), s.maxima.end(),
            [](const Rational_point& p, const Rational_point& q) { return compare_angles(p, q) < 0; });
  return s;
}

// F(theta) of the exact reference: the normal of the basin [m_j, m_{j+1}) that
// contains theta (index into s.normals).
std::size_t exact_basin(const Exact_structure& s, const Rational_point& theta) {
  const std::size_t n = s.normals.size();
  if (n == 1) return 0;
  // The maximum at or before theta (cyclically), then the normal after it.
  std::size_t m = s.maxima.size() - 1;
  for (std::size_t i = 0; i < s.maxima.size(); ++i)
    if (compare_angles(s.maxima[i], theta) <= 0) m = i;
  const Rational_point& max = s.maxima[m];
  for (std::size_t j = 0; j < n; ++j) {
    const Rational_point& next_max = s.maxima[(m + 1) % s.maxima.size()];
    if (strictly_between(max, s.normals[j], next_max)) return j;
  }
  return n;  // not reached when the structure alternates
}

Rational_point area_centroid(const std::vector<Rational_point>& outline) {
  Rational twice_area = 0, cx = 0, cy = 0;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Rational_point& a = outline[i];
    const Rational_point& b = outline[(i + 1) % outline.size()];
    const Rational c = a.x * b.y - a.y * b.x;
    twice_area += c;
    cx += (a.x + b.x) * c;
    cy += (a.y + b.y) * c;
  }
  return {cx / (3 * twice_area), cy / (3 * twice_area)};
}

std::string describe(const Push_function& f) {
  std::ostringstream out;
  out.precision(12);
  out << "library: " << f.size() << " stable orientations, symmetry " << f.symmetry_order()
      << (f.symmetry_is_exact() ? " (exact)" : " (approximate)") << "\n";
  for (const Stable_orientation& s : f.stable_orientations())
    out << "  #" << s.index << ": normal " << s.contact_normal.degrees() << " deg " << s.contact_normal.exact_string()
        << ", basin [" << s.basin.begin().degrees() << ", " << s.basin.end().degrees() << "), p " << s.probability
        << ", r " << s.radius << "\n";
  return out.str();
}

// ---- Per-family statistics, printed once per test case ------------------------------

struct Family_stats {
  std::string name;
  int parts = 0;
  int oracle_unsure = 0;     // oracle inconsistent or near-degenerate: refined checks skipped
  int under_resolved = 0;    // basins too narrow for the samples: sampled checks skipped
  int theta_checked = 0;
  int theta_skipped = 0;
  int stable_total = 0;
  int order_one = 0;
  double seconds = 0;
  void print() const {
    std::cout << "[properties] " << name << ": " << parts << " parts, " << stable_total << " stable orientations, "
              << oracle_unsure << " near-degenerate for the oracle, " << under_resolved
              << " under-resolved by sampling, F checked at " << theta_checked << " angles (" << theta_skipped
              << " skipped near a basin boundary), symmetry order 1: " << order_one << ", " << seconds << " s\n";
  }
};

// ---- The main check -------------------------------------------------------------

void check_part(const std::vector<Rational_point>& outline, const Rational_point& com, bool com_given,
                std::uint64_t seed, Rng& rng, Family_stats& stats, bool expect_generic) {
  CAPTURE(seed);
  INFO("family " << stats.name << ", outline " << to_string(outline) << ", com " << to_string(com)
                 << (com_given ? " (given)" : " (area centroid)"));
  ++stats.parts;

  const Part part = com_given ? Part(outline, com) : Part(outline);
  REQUIRE(part.center_of_mass() == com);
  const Push_function f(part);
  INFO(describe(f));
  const Push_oracle oracle(outline, com, oracle_samples);
  INFO(oracle.describe());
  const Exact_structure exact = exact_structure(outline, com);

  const auto& stable = f.stable_orientations();
  const std::size_t n = stable.size();
  stats.stable_total += static_cast<int>(n);
  REQUIRE(n >= 1);
  REQUIRE(f.center_of_mass() == com);

  // Hull: the library's equals an independent monotone chain's.
  REQUIRE(f.hull() == exact.hull);

  // Structure (exact): indices, order, basins chained, probabilities.
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Stable_orientation& s = stable[i];
    CAPTURE(i);
    CHECK(s.index == static_cast<int>(i) + 1);
    if (i + 1 < n) CHECK(s.contact_normal < stable[i + 1].contact_normal);
    CHECK(s.basin.ends() == Arc::Ends::closed_begin);
    CHECK(s.basin.begin() == f.maximum(i));
    CHECK(s.basin.end() == stable[(i + 1) % n].basin.begin());
    CHECK(s.basin.contains(s.contact_normal));
    CHECK(Direction::is_strictly_between(s.basin.begin(), s.contact_normal, s.basin.end()));
    CHECK(f.basin_index(s.contact_normal) == i);
    CHECK(f(s.contact_normal) == s.contact_normal);
    CHECK(f.basin_index(f.maximum(i)) == i);  // basins are half-open [begin, end)
    if (n > 1) {
      // Just before the maximum that begins basin i lies basin i - 1.
      const Direction before = f.maximum(i) - tiny_turn();
      CHECK(f.basin_index(before) == (i + n - 1) % n);
    }
    // The edge: a hull edge whose outward normal is the contact normal and
    // whose foot of the perpendicular from C lies strictly inside.
    const Rational_point edge = s.edge_end - s.edge_begin;
    CHECK(same_direction(vector_of(s.contact_normal), Rational_point{edge.y, -edge.x}));
    const Rational t = dot(com - s.edge_begin, edge);
    CHECK(sgn(t) > 0);
    CHECK(t < dot(edge, edge));
    const double exact_radius = std::fabs(cross(edge, com - s.edge_begin).get_d()) / std::sqrt(dot(edge, edge).get_d());
    CHECK(s.radius == Approx(exact_radius).epsilon(1e-12));
    const double width = s.basin.width_degrees();
    CHECK(s.probability == Approx(width / 360.0).epsilon(1e-12).margin(1e-15));
    CHECK(s.margin_ccw_degrees == Approx(ccw_degrees(s.contact_normal.degrees(), s.basin.end().degrees())).margin(1e-9));
    CHECK(s.margin_cw_degrees == Approx(ccw_degrees(s.basin.begin().degrees(), s.contact_normal.degrees())).margin(1e-9));
    total += s.probability;
  }
  CHECK(std::fabs(total - 1.0) <= 1e-12);

  // Exact reference: the same stable normals, edges and maxima.
  REQUIRE(exact.normals.size() == n);
  REQUIRE(exact.maxima.size() == n);
  std::vector<Rational_point> library_maxima;
  for (std::size_t i = 0; i < n; ++i) {
    CAPTURE(i);
    CHECK(same_direction(vector_of(stable[i].contact_normal), exact.normals[i]));
    CHECK(stable[i].edge_begin == exact.edge_begin[i]);
    CHECK(stable[i].edge_end == exact.edge_end[i]);
    library_maxima.push_back(vector_of(f.maximum(i)));
  }
  std::sort(library_maxima.begin(), library_maxima.end(),
            [](const Rational_point& p, const Rational_point& q) { return compare_angles(p, q) < 0; });
  for (std::size_t i = 0; i < n; ++i) CHECK(same_direction(library_maxima[i], exact.maxima[i]));

  // F at random exact directions, against the exact reference (including
  // directions exactly on maxima and minima).
  for (int k = 0; k < 40; ++k) {
    Rational_point theta;
    const std::uint64_t kind = uniform_below(rng, 4);
    if (kind == 0)
      theta = exact.maxima[uniform_below(rng, n)];
    else if (kind == 1)
      theta = exact.normals[uniform_below(rng, n)];
    else
      theta = {Rational(uniform_int(rng, -1000000000, 1000000000)), Rational(uniform_int(rng, -1000000000, 1000000000))};
    if (sgn(theta.x) == 0 && sgn(theta.y) == 0) continue;
    CAPTURE(to_string(theta));
    const std::size_t j = exact_basin(exact, theta);
    REQUIRE(j < n);
    CHECK(f.basin_index(direction_of(theta)) == j);
    CHECK(same_direction(vector_of(f(direction_of(theta))), exact.normals[j]));
  }

  // F on arcs: the basins an arc's points reach, in counter-clockwise order
  // from F of its first point, and the closed image arc.
  {
    const auto pick = [&]() -> Rational_point {
      const std::uint64_t kind = uniform_below(rng, 3);
      if (kind == 0) return exact.maxima[uniform_below(rng, n)];
      if (kind == 1) return exact.normals[uniform_below(rng, n)];
      Rational_point v{Rational(uniform_int(rng, -1000, 1000)), Rational(uniform_int(rng, -1000, 1000))};
      if (sgn(v.x) == 0 && sgn(v.y) == 0) v = {1, 0};
      return v;
    };
    const Arc::Ends all_ends[] = {Arc::Ends::open, Arc::Ends::closed_begin, Arc::Ends::closed};
    for (int k = 0; k < 20; ++k) {
      const Rational_point b = pick(), e = pick();
      if (compare_angles(b, e) == 0) continue;
      const Arc::Ends ends = all_ends[uniform_below(rng, 3)];
      CAPTURE(to_string(b), to_string(e), static_cast<int>(ends));
      const Arc arc(direction_of(b), direction_of(e), ends);
      const Rational_point first = ends == Arc::Ends::open ? vector_of(direction_of(b) + tiny_turn()) : b;
      const Rational_point last = ends == Arc::Ends::closed ? e : vector_of(direction_of(e) - tiny_turn());
      std::size_t passed = 0;  // maxima in (first, last]: each begins a new basin
      for (const Rational_point& m : exact.maxima)
        if (strictly_between(first, m, last) || compare_angles(m, last) == 0) ++passed;
      if (passed >= n) continue;  // back in the first basin: not a simple image
      const std::size_t i0 = exact_basin(exact, first);
      const std::size_t i1 = exact_basin(exact, last);
      std::vector<std::size_t> expected;
      for (std::size_t m = 0; m <= passed; ++m) expected.push_back((i0 + m) % n);
      REQUIRE(expected.back() == i1);
      CHECK(f.image_indices(arc) == expected);
      const Arc image = f.image(arc);
      CHECK(image.ends() == Arc::Ends::closed);
      CHECK(image.begin() == stable[i0].contact_normal);
      CHECK(image.end() == stable[i1].contact_normal);
    }
    const Rational_point start = pick();
    const std::size_t i0 = exact_basin(exact, start);
    std::vector<std::size_t> all;
    for (std::size_t m = 0; m < n; ++m) all.push_back((i0 + m) % n);
    CAPTURE(to_string(start));
    CHECK(f.image_indices(Arc::full_circle(direction_of(start))) == all);
  }

  // r(theta): the library's numeric radius against brute force.
  for (int k = 0; k < 20; ++k) {
    const double theta = uniform_unit(rng) * 2 * pi;
    CAPTURE(theta);
    CHECK(f.radius(theta) == Approx(oracle.radius(theta)).epsilon(1e-11));
  }

  // The brute-force oracle.
  const bool oracle_sure = oracle.consistent() && oracle.smallest_relative_switch_slope() > 1e-9;
  if (!oracle_sure) {
    ++stats.oracle_unsure;
    return;
  }
  REQUIRE(oracle.minima().size() == n);
  // Pair library orientation 0 with the nearest oracle minimum, then cyclically.
  std::size_t offset = 0;
  const double first = stable[0].contact_normal.radians();
  for (std::size_t j = 1; j < n; ++j)
    if (std::fabs(angle_difference(oracle.minima()[j], first)) < std::fabs(angle_difference(oracle.minima()[offset], first)))
      offset = j;
  const std::vector<double> refined = oracle.refined_probabilities();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + offset) % n;
    CAPTURE(i, j);
    CHECK(std::fabs(degrees_difference(stable[i].contact_normal.degrees(), oracle.minima()[j] * degrees_per_radian)) <=
          angle_tolerance_degrees);
    CHECK(std::fabs(degrees_difference(f.maximum(i).degrees(), oracle.maxima()[j] * degrees_per_radian)) <=
          angle_tolerance_degrees);
    CHECK(std::fabs(stable[i].probability - refined[j]) <= 1e-9);
    const double next_max = oracle.maxima()[(j + 1) % n] * degrees_per_radian;
    const double minimum = oracle.minima()[j] * degrees_per_radian;
    CHECK(std::fabs(stable[i].margin_ccw_degrees - ccw_degrees(minimum, next_max)) <= angle_tolerance_degrees);
    CHECK(std::fabs(stable[i].margin_cw_degrees - ccw_degrees(oracle.maxima()[j] * degrees_per_radian, minimum)) <=
          angle_tolerance_degrees);
    CHECK(stable[i].radius == Approx(oracle.minimum_radii()[j]).epsilon(1e-10));
  }

  if (!oracle.well_conditioned(4)) {
    ++stats.under_resolved;
  } else {
    // Sampled probabilities: each basin's sample count is off by at most one
    // sample at each of its two ends, plus one for the half-open grid.
    const double tolerance = 3.0 / static_cast<double>(oracle.samples()) + 1e-12;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + offset) % n;
      CAPTURE(i, j);
      CHECK(std::fabs(stable[i].probability - oracle.sampled_probabilities()[j]) <= tolerance);
    }
    // F at random angles, by sampled descent, away from basin boundaries.
    for (int k = 0; k < 100; ++k) {
      const Rational_point v{Rational(uniform_int(rng, -1000000000, 1000000000)),
                             Rational(uniform_int(rng, -1000000000, 1000000000))};
      if (sgn(v.x) == 0 && sgn(v.y) == 0) continue;
      const double theta = angle_degrees(v) / degrees_per_radian;
      if (oracle.distance_to_maximum(theta) < 3 * oracle.sample_width()) {
        ++stats.theta_skipped;
        continue;
      }
      ++stats.theta_checked;
      CAPTURE(to_string(v), theta);
      const Direction d = direction_of(v);
      const std::size_t i = f.basin_index(d);
      const std::size_t j = oracle.descend(theta);
      REQUIRE(i < n);
      CHECK((i + offset) % n == j);
      CHECK(std::fabs(degrees_difference(f(d).degrees(), oracle.minima()[j] * degrees_per_radian)) <=
            angle_tolerance_degrees);
    }
  }

  // Symmetry: compare with the oracle when its verdict is clear (no shift
  // within a factor of 2 of the tolerance).
  std::vector<double> deviation;
  const int order = oracle.symmetry_order(default_symmetry_tolerance_degrees, &deviation);
  bool clear = true;
  for (std::size_t k = 2; k < deviation.size(); ++k)
    if (deviation[k] > 0.5 * default_symmetry_tolerance_degrees && deviation[k] < 2 * default_symmetry_tolerance_degrees)
      clear = false;
  if (clear) CHECK(f.symmetry_order() == order);
  if (order == 1) ++stats.order_one;
  if (expect_generic) CHECK(f.symmetry_order() == 1);
}

// A generated part: its outline and, optionally, its center of mass.
struct Generated_part {
  std::vector<Rational_point> outline;
  std::optional<Rational_point> com;
};

// `generate(rng)` returns an outline (the center of mass is then chosen here)
// or a Generated_part. `degenerate`: the family is built on exact
// degeneracies that doubles cannot classify, so the brute-force oracle may
// abstain on every part (the exact reference still checks them all).
template <class Generate>
void run_family(const std::string& name, std::uint64_t family, int count, Generate generate, bool degenerate = false) {
  Family_stats stats;
  stats.name = name;
  const auto start = std::chrono::steady_clock::now();
  for (int index = 0; index < count; ++index) {
    const std::uint64_t seed = seed_for(family, static_cast<std::uint64_t>(index));
    Rng rng(seed);
    Generated_part part;
    if constexpr (std::is_same_v<decltype(generate(rng)), Generated_part>)
      part = generate(rng);
    else
      part.outline = generate(rng);
    // The center of mass: given (random, strictly inside the hull) three times
    // in four, else the exact area centroid.
    const bool given = part.com.has_value() || uniform_below(rng, 4) != 0;
    const Rational_point com =
        part.com ? *part.com : given ? random_point_inside_hull(rng, part.outline) : area_centroid(part.outline);
    check_part(part.outline, com, given, seed, rng, stats, /*expect_generic=*/!degenerate);
  }
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stats.print();
  if (!degenerate) {
    CHECK(stats.oracle_unsure * 20 <= stats.parts);  // the oracle checked at least 95%
    CHECK(stats.under_resolved * 5 <= stats.parts);
  }
}

bool strictly_inside(const std::vector<Rational_point>& hull, const Rational_point& p) {
  for (std::size_t i = 0; i < hull.size(); ++i)
    if (sgn(orientation(hull[i], hull[(i + 1) % hull.size()], p)) <= 0) return false;
  return true;
}

// A convex polygon whose center of mass has its foot of the perpendicular
// exactly on an end point of one hull edge, or of two edges at once: the
// boundary case MODEL.md section 2 declares not stable.
Generated_part degenerate_foot_part(Rng& rng) {
  for (;;) {
    const std::vector<Rational_point> hull = random_convex_polygon(rng, 14, Grid::integer, 1000);
    const std::size_t n = hull.size();
    // The perpendicular to edge i through its begin (end = false) or end.
    struct Line {
      Rational_point point, normal;  // {x : <x - point, normal> = 0}
    };
    const auto perpendicular = [&](std::size_t i, bool end) {
      const Rational_point& a = hull[i];
      const Rational_point& b = hull[(i + 1) % n];
      return Line{end ? b : a, b - a};
    };
    const Line first = perpendicular(uniform_below(rng, n), bernoulli(rng, 1, 2));
    if (bernoulli(rng, 1, 2)) {  // two degeneracies: intersect two perpendiculars
      for (int attempt = 0; attempt < 20; ++attempt) {
        const Line second = perpendicular(uniform_below(rng, n), bernoulli(rng, 1, 2));
        const Rational det = cross(first.normal, second.normal);
        if (sgn(det) == 0) continue;
        const Rational c1 = dot(first.point, first.normal);
        const Rational c2 = dot(second.point, second.normal);
        const Rational_point p{(c1 * second.normal.y - c2 * first.normal.y) / det,
                               (first.normal.x * c2 - second.normal.x * c1) / det};
        if (strictly_inside(hull, p)) return {hull, p};
      }
    }
    // Along the perpendicular, into the part, until strictly inside.
    const Rational_point inward{-first.normal.y, first.normal.x};
    Rational lambda = 1;
    for (int k = 0; k < 80; ++k, lambda /= 2) {
      const Rational_point p{first.point.x + lambda * inward.x, first.point.y + lambda * inward.y};
      if (strictly_inside(hull, p)) return {hull, p};
    }
  }
}

// An outline with vertices inserted on its edges (straight-on vertices),
// repeated vertices, and either orientation: the library must clean it to the
// same part.
std::vector<Rational_point> noisy(Rng& rng, const std::vector<Rational_point>& outline) {
  std::vector<Rational_point> out;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Rational_point& a = outline[i];
    const Rational_point& b = outline[(i + 1) % outline.size()];
    out.push_back(a);
    if (bernoulli(rng, 1, 4)) out.push_back(a);
    const std::int64_t inserted = bernoulli(rng, 1, 3) ? uniform_int(rng, 1, 3) : 0;
    for (std::int64_t k = 1; k <= inserted; ++k) {
      const Rational t = ratio(k, inserted + 1);
      out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  }
  if (bernoulli(rng, 1, 2)) std::reverse(out.begin(), out.end());
  return out;
}

// ---- Brute-force hull ---------------------------------------------------------------

std::vector<Rational_point> brute_force_hull(const std::vector<Rational_point>& input) {
  std::vector<Rational_point> points;
  for (const Rational_point& p : input)
    if (std::find(points.begin(), points.end(), p) == points.end()) points.push_back(p);
  const auto lowest_first = [](const Rational_point& a, const Rational_point& b) {
    return a.y < b.y || (a.y == b.y && a.x < b.x);
  };
  if (points.size() <= 1) return points;
  // (p, q) is a counter-clockwise hull edge between strictly convex vertices
  // when every point is strictly left of it or on the closed segment.
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = 0; j < points.size(); ++j) {
      if (i == j) continue;
      const Rational_point& p = points[i];
      const Rational_point& q = points[j];
      bool ok = true;
      for (const Rational_point& r : points) {
        const int side = sgn(orientation(p, q, r));
        if (side > 0) continue;
        if (side < 0) {
          ok = false;
          break;
        }
        const Rational along = dot(r - p, q - p);
        if (sgn(along) < 0 || along > dot(q - p, q - p)) {
          ok = false;
          break;
        }
      }
      if (ok) edges.push_back({i, j});
    }
  std::size_t start = 0;
  for (std::size_t i = 1; i < points.size(); ++i)
    if (lowest_first(points[i], points[start])) start = i;
  std::vector<Rational_point> hull{points[start]};
  std::size_t at = start;
  for (std::size_t guard = 0; guard <= points.size(); ++guard) {
    std::size_t next = at;
    for (const auto& e : edges)
      if (e.first == at) next = e.second;
    if (next == start || next == at) break;
    hull.push_back(points[next]);
    at = next;
  }
  return hull;
}

// Directions from a small pool so that equal and opposite ones recur.
Rational_point pool_direction(Rng& rng) {
  static const std::vector<Rational_point> pool = {
      {1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 1}, {-1, 1}, {-1, -1}, {1, -1}, {3, 4}, {-3, -4}, {4, -3}, {-4, 3},
      {5, 12}, {-5, -12}, {7, -24}, {-7, 24}, {2, 1}, {-2, -1}, {1, 1000000}, {-1, -1000000}};
  Rational_point d = pool[uniform_below(rng, pool.size())];
  const Rational scale = ratio(uniform_int(rng, 1, 7), uniform_int(rng, 1, 5));
  return {d.x * scale, d.y * scale};
}

}  // namespace

// ======================================================================================

TEST_CASE("random part generators are reproducible and produce simple polygons", "[properties][generators]") {
  for (std::uint64_t index = 0; index < 60; ++index) {
    const std::uint64_t seed = seed_for(99, index);
    CAPTURE(seed);
    Rng a(seed), b(seed);
    std::vector<Rational_point> outlines[4] = {random_convex_polygon(a, 30), random_star_polygon(a, 20),
                                               random_comb_polygon(a, 8), random_convex_polygon(a, 12, Grid::rational)};
    CHECK(outlines[0] == random_convex_polygon(b, 30));
    CHECK(outlines[1] == random_star_polygon(b, 20));
    CHECK(outlines[2] == random_comb_polygon(b, 8));
    CHECK(outlines[3] == random_convex_polygon(b, 12, Grid::rational));
    for (const auto& outline : outlines) {
      INFO(to_string(outline));
      REQUIRE(outline.size() >= 3);
      CHECK(sgn(twice_signed_area(outline)) > 0);
      // Simple: no two non-adjacent edges meet, adjacent ones only at their
      // shared vertex.
      const std::size_t n = outline.size();
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
          const Rational_point &p1 = outline[i], &p2 = outline[(i + 1) % n];
          const Rational_point &q1 = outline[j], &q2 = outline[(j + 1) % n];
          const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
          const int o1 = sgn(orientation(p1, p2, q1)), o2 = sgn(orientation(p1, p2, q2));
          const int o3 = sgn(orientation(q1, q2, p1)), o4 = sgn(orientation(q1, q2, p2));
          if (adjacent) {
            // Must not fold back onto each other.
            const Rational_point& shared = j == i + 1 ? p2 : p1;
            const Rational_point& other_p = j == i + 1 ? p1 : p2;
            const Rational_point& other_q = j == i + 1 ? q2 : q1;
            if (sgn(orientation(other_p, shared, other_q)) == 0) CHECK(sgn(dot(other_p - shared, other_q - shared)) < 0);
            continue;
          }
          const bool proper = o1 * o2 < 0 && o3 * o4 < 0;
          const auto on_segment = [](const Rational_point& a, const Rational_point& bb, const Rational_point& c) {
            return sgn(orientation(a, bb, c)) == 0 && sgn(dot(c - a, bb - a)) >= 0 && dot(c - a, bb - a) <= dot(bb - a, bb - a);
          };
          const bool touching = on_segment(p1, p2, q1) || on_segment(p1, p2, q2) || on_segment(q1, q2, p1) ||
                                on_segment(q1, q2, p2);
          CAPTURE(i, j);
          CHECK_FALSE(proper);
          CHECK_FALSE(touching);
        }
    }
    const Rational_point c = random_point_inside_hull(a, outlines[1]);
    const std::vector<Rational_point> hull = simple_convex_hull(outlines[1]);
    for (std::size_t i = 0; i < hull.size(); ++i) CHECK(sgn(orientation(hull[i], hull[(i + 1) % hull.size()], c)) > 0);
  }
}

TEST_CASE("push function agrees with brute force: random convex polygons, integer grid", "[properties][push]") {
  run_family("convex, integer grid", 1, 300, [](Rng& rng) { return random_convex_polygon(rng, 40); });
}

TEST_CASE("push function agrees with brute force: random convex polygons, rational", "[properties][push]") {
  run_family("convex, rational", 2, 150, [](Rng& rng) { return random_convex_polygon(rng, 24, Grid::rational); });
}

TEST_CASE("push function agrees with brute force: small convex polygons", "[properties][push]") {
  run_family("convex, 3..5 vertices, small grid", 3, 300,
             [](Rng& rng) { return random_convex_polygon(rng, 5, Grid::integer, 1000); });
}

TEST_CASE("push function agrees with brute force: random star-shaped polygons", "[properties][push]") {
  run_family("star-shaped, integer grid", 4, 300, [](Rng& rng) {
    return random_star_polygon(rng, static_cast<std::size_t>(uniform_int(rng, 4, 40)));
  });
  run_family("star-shaped, rational", 5, 100, [](Rng& rng) {
    return random_star_polygon(rng, static_cast<std::size_t>(uniform_int(rng, 4, 16)), Grid::rational, 1000);
  });
}

TEST_CASE("push function agrees with brute force: combs and forks with deep notches", "[properties][push]") {
  run_family("comb / fork", 6, 250, [](Rng& rng) { return random_comb_polygon(rng, 10); });
}

namespace {

// Regular n-gons, 6-decimal coordinates, centred at the origin, with the
// given radii: F must have period 360 / n to within the default tolerance.
void check_regular_polygons(const std::vector<Rational>& radii, const std::string& name) {
  const Rational phases[] = {Rational(0), ratio(15, 2), ratio(1234567, 100000)};
  Family_stats stats;
  stats.name = name;
  double worst_deviation = 0;
  for (int n = 3; n <= 12; ++n)
    for (const Rational& radius : radii)
      for (const Rational& phase : phases)
        for (int given = 0; given < 2; ++given) {
          CAPTURE(n, radius.get_str(), phase.get_str(), given);
          const std::vector<Rational_point> outline = regular_polygon_6dp(n, radius, phase);
          const Rational_point com = given ? Rational_point{0, 0} : area_centroid(outline);
          Rng rng(seed_for(7, static_cast<std::uint64_t>(n)));
          check_part(outline, com, given != 0, 0, rng, stats, false);
          const Push_function f(given ? Part(outline, com) : Part(outline));
          Push_oracle oracle(outline, com, oracle_samples);
          std::vector<double> deviation;
          oracle.symmetry_order(default_symmetry_tolerance_degrees, &deviation);
          const double d = deviation[static_cast<std::size_t>(n)];
          worst_deviation = std::max(worst_deviation, d);
          INFO(describe(f) << oracle.describe() << "oracle deviation for k = n: " << d << " deg");
          REQUIRE(f.size() == static_cast<std::size_t>(n));
          CHECK(f.symmetry_order() == n);
          // Only the square's 6-decimal outline is exactly symmetric (rounding
          // commutes with the quarter turn (x, y) -> (-y, x)): no rational
          // outline has exact 3-, 5- or 6-fold symmetry, and rounding breaks
          // the 8- and 12-gons' symmetry beyond the quarter turn.
          CHECK(f.symmetry_is_exact() == (n == 4));
          for (const Stable_orientation& s : f.stable_orientations())
            CHECK(s.probability == Approx(1.0 / n).margin(1e-6));
        }
  stats.print();
  std::cout << "[properties] " << name << ": largest deviation from " << "n-fold symmetry " << worst_deviation
            << " deg (tolerance " << default_symmetry_tolerance_degrees << ")\n";
}

}  // namespace

TEST_CASE("push function agrees with exact reference: foot of the perpendicular exactly on an end point",
          "[properties][push][exact]") {
  run_family("convex, degenerate center of mass", 16, 300, degenerate_foot_part, /*degenerate=*/true);
}

TEST_CASE("push function agrees with brute force: outlines with straight-on and repeated vertices, either orientation",
          "[properties][push]") {
  std::vector<std::pair<std::vector<Rational_point>, std::vector<Rational_point>>> cases;
  run_family("noisy star-shaped and combs", 17, 150, [&cases](Rng& rng) {
    const std::vector<Rational_point> clean = bernoulli(rng, 1, 2)
                                                  ? random_star_polygon(rng, static_cast<std::size_t>(uniform_int(rng, 4, 20)))
                                                  : random_comb_polygon(rng, 5);
    std::vector<Rational_point> dirty = noisy(rng, clean);
    cases.push_back({clean, dirty});
    return dirty;
  });
  // The cleaned part pushes exactly like the clean outline.
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto& [clean, dirty] = cases[k];
    CAPTURE(k, to_string(dirty));
    const Push_function f{Part(clean)};
    const Push_function g{Part(dirty)};
    REQUIRE(f.size() == g.size());
    CHECK(f.center_of_mass() == g.center_of_mass());
    for (std::size_t i = 0; i < f.size(); ++i) {
      CHECK(f.stable_orientations()[i].contact_normal == g.stable_orientations()[i].contact_normal);
      CHECK(f.maximum(i) == g.maximum(i));
    }
  }
}

TEST_CASE("regular n-gons with 6-decimal coordinates have symmetry order n", "[properties][symmetry]") {
  // Radii of 10 units and more: rounding to 6 decimals moves directions by at
  // most about 1.5e-5 degrees, well inside the 1e-4 degree tolerance.
  check_regular_polygons({Rational(10), ratio(254, 10), Rational(100), Rational(1000)}, "regular n-gons, radius >= 10");
}

// Hidden (run with "[tolerance]"): with radius 1 (a part of 1 inch, or 2 mm,
// stored with 6 decimals) the rounding moves directions by up to about 1.5e-4
// degrees, more than the default tolerance, and some n-gons lose their
// symmetry. Left here for the tolerance decision; see the report.
TEST_CASE("regular n-gons of radius 1 with 6-decimal coordinates have symmetry order n", "[.][tolerance]") {
  check_regular_polygons({Rational(1), ratio(1, 2)}, "regular n-gons, radius 1 and 1/2");
}

TEST_CASE("squares and 2x1 rectangles have exact symmetry 4 and 2", "[properties][symmetry]") {
  for (std::uint64_t index = 0; index < 100; ++index) {
    const std::uint64_t seed = seed_for(8, index);
    CAPTURE(seed);
    Rng rng(seed);
    // Side vector: an integer vector in a random direction (a Pythagorean or
    // arbitrary one), corner at a random integer point.
    Rational_point side{Rational(uniform_int(rng, -1000, 1000)), Rational(uniform_int(rng, -1000, 1000))};
    if (sgn(side.x) == 0 && sgn(side.y) == 0) side = {1, 0};
    if (index < 4) side = {Rational(1 + static_cast<long>(index)), 0};  // axis-aligned too
    const Rational_point corner{Rational(uniform_int(rng, -100000, 100000)), Rational(uniform_int(rng, -100000, 100000))};
    const Rational_point up{-side.y, side.x};
    for (int stretch = 1; stretch <= 2; ++stretch) {
      CAPTURE(stretch);
      const Rational_point a = corner;
      const Rational_point b{a.x + stretch * side.x, a.y + stretch * side.y};
      const Rational_point c{b.x + up.x, b.y + up.y};
      const Rational_point d{a.x + up.x, a.y + up.y};
      std::vector<Rational_point> outline = {a, b, c, d};
      if (index % 2) std::reverse(outline.begin(), outline.end());
      INFO(to_string(outline));
      const bool given = index % 3 == 0;
      const Rational_point center{(a.x + c.x) / 2, (a.y + c.y) / 2};
      const Push_function f(given ? Part(outline, center) : Part(outline));
      INFO(describe(f));
      const int expected = stretch == 1 ? 4 : 2;
      CHECK(f.center_of_mass() == center);
      CHECK(f.size() == static_cast<std::size_t>(4));
      CHECK(f.symmetry_order() == expected);
      CHECK(f.symmetry_is_exact());
      // Square: 90 degrees each. 2x1 rectangle: the long edges' basins span
      // the diagonals' angle 2 atan(2), the short edges' 2 atan(1/2).
      for (std::size_t i = 0; i < 4; ++i) {
        const double p = f.stable_orientations()[i].probability;
        if (stretch == 1)
          CHECK(p == Approx(0.25).margin(1e-12));
        else
          CHECK(std::min(std::fabs(p - std::atan(2.0) / pi), std::fabs(p - std::atan(0.5) / pi)) <= 1e-12);
        CHECK(p == Approx(f.stable_orientations()[(i + 2) % 4].probability).margin(1e-15));
      }
      // Exactly: orientation i + 4 / expected is orientation i turned by 360 / expected.
      const std::size_t shift = 4 / static_cast<std::size_t>(expected);
      for (std::size_t i = 0; i < 4; ++i) {
        const Direction turn = expected == 4 ? Direction().quarter_turn() : Direction().opposite();
        CHECK(f.stable_orientations()[(i + shift) % 4].contact_normal == f.stable_orientations()[i].contact_normal + turn);
        CHECK(f.maximum((i + shift) % 4) == f.maximum(i) + turn);
      }
    }
  }
}

TEST_CASE("exact degenerate cases: a foot of the perpendicular on an end point is not stable",
          "[properties][push][exact]") {
  // Bottom edge (0,0)-(10,0); C = (0, 5) has its foot exactly at (0, 0).
  const std::vector<Rational_point> outline = {{0, 0}, {10, 0}, {10, 10}, {-5, 10}};
  const Direction down(Rational(0), Rational(-1));
  {
    const Push_function f(Part(outline, Rational_point{0, 5}));
    INFO(describe(f));
    for (std::size_t i = 0; i < f.size(); ++i) {
      CHECK(f.stable_orientations()[i].contact_normal != down);
      CHECK(f.maximum(i) != down);
    }
    CHECK(f.size() == exact_structure(outline, {0, 5}).normals.size());
  }
  {  // C a hair to the right: the foot is inside, the edge is stable
    const Rational_point com{Rational(mpz_class(1), mpz_class("1000000000000000000000000")), Rational(5)};
    const Push_function f(Part(outline, com));
    INFO(describe(f));
    bool found = false;
    for (const Stable_orientation& s : f.stable_orientations()) found = found || s.contact_normal == down;
    CHECK(found);
    CHECK(f.size() == exact_structure(outline, com).normals.size());
  }
  {  // a hair to the left: outside again
    const Rational_point com{Rational(mpz_class(-1), mpz_class("1000000000000000000000000")), Rational(5)};
    const Push_function f(Part(outline, com));
    INFO(describe(f));
    for (const Stable_orientation& s : f.stable_orientations()) CHECK(s.contact_normal != down);
    CHECK(f.size() == exact_structure(outline, com).normals.size());
  }
}

TEST_CASE("push function is exactly invariant under reversal, shifts, translation, rotation, scaling, mirroring",
          "[properties][push][exact]") {
  for (std::uint64_t index = 0; index < 60; ++index) {
    const std::uint64_t seed = seed_for(9, index);
    CAPTURE(seed);
    Rng rng(seed);
    const std::vector<Rational_point> outline =
        index % 3 == 0 ? random_comb_polygon(rng, 6) : index % 3 == 1 ? random_star_polygon(rng, 12) : random_convex_polygon(rng, 16);
    const Rational_point com = random_point_inside_hull(rng, outline);
    INFO(to_string(outline) << " com " << to_string(com));
    const Push_function f(Part(outline, com));
    const std::size_t n = f.size();

    // Transform: v -> A v + t with A = s R (or a mirror). Orientations map by
    // the direction map of A.
    const auto check_transformed = [&](const char* what, const std::vector<Rational_point>& outline2,
                                       const Rational_point& com2, auto map_direction) {
      INFO(what);
      const Push_function g(Part(outline2, com2));
      REQUIRE(g.size() == n);
      for (std::size_t i = 0; i < n; ++i) {
        const Direction mapped = map_direction(f.stable_orientations()[i].contact_normal);
        const Direction mapped_max = map_direction(f.maximum(i));
        bool found = false;
        for (std::size_t j = 0; j < n; ++j) {
          if (g.stable_orientations()[j].contact_normal != mapped) continue;
          found = true;
          CHECK(g.stable_orientations()[j].probability == Approx(f.stable_orientations()[i].probability).margin(1e-12));
        }
        CHECK(found);
        bool found_max = false;
        for (std::size_t j = 0; j < n; ++j) found_max = found_max || g.maximum(j) == mapped_max;
        CHECK(found_max);
      }
      CHECK(g.symmetry_order() == f.symmetry_order());
    };
    const auto identity = [](const Direction& d) { return d; };

    std::vector<Rational_point> reversed(outline.rbegin(), outline.rend());
    check_transformed("reversed", reversed, com, identity);

    std::vector<Rational_point> shifted = outline;
    std::rotate(shifted.begin(), shifted.begin() + static_cast<std::ptrdiff_t>(uniform_below(rng, outline.size())), shifted.end());
    check_transformed("cyclic shift", shifted, com, identity);

    const Rational_point t{ratio(uniform_int(rng, -1000000, 1000000), uniform_int(rng, 1, 1000)),
                           ratio(uniform_int(rng, -1000000, 1000000), uniform_int(rng, 1, 1000))};
    const Rational s = ratio(uniform_int(rng, 1, 1000), uniform_int(rng, 1, 1000));
    const Rational_point unit = random_unit_circle_point(rng, 1000);
    const auto transform = [&](const Rational_point& p, bool mirror) {
      const Rational_point q = rotate(Rational_point{mirror ? -p.x : p.x, p.y}, unit);
      return Rational_point{s * q.x + t.x, s * q.y + t.y};
    };
    for (int mirror = 0; mirror < 2; ++mirror) {
      std::vector<Rational_point> moved;
      for (const Rational_point& p : outline) moved.push_back(transform(p, mirror != 0));
      const Direction rotation = direction_of(unit);
      if (mirror) {
        check_transformed("mirrored, rotated, scaled, translated", moved, transform(com, true),
                          [&](const Direction& d) { return Direction(-d.x(), d.y()) + rotation; });
      } else {
        check_transformed("rotated, scaled, translated", moved, transform(com, false),
                          [&](const Direction& d) { return d + rotation; });
      }
    }
  }
}

TEST_CASE("Direction::from_degrees is within its error bound; multiples of 90 are exact", "[properties][direction]") {
  Rng rng(seed_for(10, 0));
  const double bounds[] = {1e-12, 1e-9, 1e-6, 1e-3, 0.1, 1.0};
  std::vector<Rational> angles = {Rational(0),      Rational(90),     Rational(180),     Rational(270),
                                  Rational(360),    Rational(-90),    Rational(450),     Rational(-720),
                                  Rational(45),     Rational(30),     Rational(60),      ratio(1, 1000000000),
                                  ratio(-1, 1000000000), ratio(35999999999, 100000000), ratio(1, 3), Rational(179)};
  for (int k = 0; k < 300; ++k) angles.push_back(ratio(uniform_int(rng, -720000000, 720000000), uniform_int(rng, 1, 1000000)));
  for (const Rational& a : angles) {
    Rational reduced = a;
    reduced.canonicalize();
    // Reduce to [0, 360) exactly.
    const Rational turns_q = reduced / 360;
    mpz_class turns;
    mpz_fdiv_q(turns.get_mpz_t(), turns_q.get_num_mpz_t(), turns_q.get_den_mpz_t());
    reduced -= Rational(turns * 360);
    const double target = reduced.get_d();
    for (double bound : bounds) {
      CAPTURE(a.get_str(), bound);
      const Direction d = Direction::from_degrees(a, bound);
      const double error = std::fabs(degrees_difference(angle_degrees(vector_of(d)), target));
      // 1e-13: our own evaluation of the angle of (x, y) and of the target.
      CHECK(error <= bound + 1e-13);
      const Direction e = Direction::from_degrees(a.get_d(), bound);
      CHECK(std::fabs(degrees_difference(angle_degrees(vector_of(e)), a.get_d())) <= bound + 1e-13);
      if (reduced.get_den() == 1 && reduced.get_num() % 90 == 0) {
        const long quadrant = reduced.get_num().get_si() / 90;
        const Rational_point axis[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
        CHECK(same_direction(vector_of(d), axis[quadrant]));
        CHECK(same_direction(vector_of(e), axis[quadrant]));
        CHECK(d.degrees() == 90.0 * static_cast<double>(quadrant));
      }
    }
  }
}

TEST_CASE("Direction sums and differences of 40 exact angles stay exact", "[properties][direction]") {
  for (std::uint64_t index = 0; index < 100; ++index) {
    const std::uint64_t seed = seed_for(11, index);
    CAPTURE(seed);
    Rng rng(seed);
    Direction sum;
    Rational_point exact{1, 0};
    double degrees = 0;
    std::string ops;
    for (int k = 0; k < 40; ++k) {
      Rational_point v{Rational(uniform_int(rng, -1000, 1000)), Rational(uniform_int(rng, -1000, 1000))};
      if (sgn(v.x) == 0 && sgn(v.y) == 0) v = {0, 1};
      if (bernoulli(rng, 1, 5)) v = {v.x / 7, v.y / 3};  // rational coordinates too
      const Direction d = direction_of(v);
      const std::uint64_t op = uniform_below(rng, 6);
      ops += static_cast<char>('0' + op);
      switch (op) {
        case 0:
        case 1:  // sum: complex product
          sum = sum + d;
          exact = {exact.x * v.x - exact.y * v.y, exact.x * v.y + exact.y * v.x};
          degrees += angle_degrees(v);
          break;
        case 2:  // difference: product with the conjugate
          sum = sum - d;
          exact = {exact.x * v.x + exact.y * v.y, exact.y * v.x - exact.x * v.y};
          degrees -= angle_degrees(v);
          break;
        case 3:
          sum = -sum;
          exact = {exact.x, -exact.y};
          degrees = -degrees;
          break;
        case 4:
          sum = sum.opposite();
          exact = {-exact.x, -exact.y};
          degrees += 180;
          break;
        default:
          sum = sum.quarter_turn();
          exact = {-exact.y, exact.x};
          degrees += 90;
          break;
      }
      CAPTURE(ops);
      REQUIRE(same_direction(vector_of(sum), exact));
    }
    CHECK(sum == direction_of(exact));
    CHECK(std::fabs(degrees_difference(sum.degrees(), degrees)) < 1e-9);
    CHECK(std::fabs(degrees_difference(sum.degrees(), angle_degrees(exact))) < 1e-12);
    CHECK(sum.radians() == Approx(sum.degrees() / degrees_per_radian).epsilon(1e-15));
  }
}

TEST_CASE("Direction order is by value in [0, 360); theta and theta + 180 compare correctly", "[properties][direction]") {
  Rng rng(seed_for(12, 0));
  std::vector<Rational_point> vectors;
  for (int k = 0; k < 60; ++k) {
    const Rational_point p = pool_direction(rng);
    vectors.push_back(p);
    vectors.push_back({-p.x, -p.y});
  }
  for (int k = 0; k < 60; ++k)
    vectors.push_back({Rational(uniform_int(rng, -5, 5)), Rational(uniform_int(rng, -5, 5))});
  vectors.erase(std::remove_if(vectors.begin(), vectors.end(),
                               [](const Rational_point& p) { return sgn(p.x) == 0 && sgn(p.y) == 0; }),
                vectors.end());
  for (const Rational_point& a : vectors) {
    const Direction da = direction_of(a);
    CAPTURE(to_string(a));
    const bool upper = sgn(a.y) > 0 || (sgn(a.y) == 0 && sgn(a.x) > 0);
    CHECK((da < da.opposite()) == upper);
    CHECK((da.opposite() < da) == !upper);
    CHECK(da != da.opposite());
    CHECK(da.opposite().opposite() == da);
    CHECK(direction_of({2 * a.x, 2 * a.y}) == da);
    CHECK(da.degrees() >= 0);
    CHECK(da.degrees() < 360);
    CHECK(std::fabs(degrees_difference(da.degrees(), angle_degrees(a))) < 1e-12);
    for (const Rational_point& b : vectors) {
      const Direction db = direction_of(b);
      CAPTURE(to_string(b));
      const int c = compare_angles(a, b);
      CHECK((da < db) == (c < 0));
      CHECK((da == db) == (c == 0));
      CHECK((da > db) == (c > 0));
      CHECK((da <= db) == (c <= 0));
      CHECK((da >= db) == (c >= 0));
    }
  }
  CHECK(Direction() == direction_of({1, 0}));
  CHECK_THROWS_AS(Direction(Rational(0), Rational(0)), std::invalid_argument);
}

TEST_CASE("Direction::is_strictly_between matches an exact reference", "[properties][direction]") {
  Rng rng(seed_for(13, 0));
  for (int k = 0; k < 4000; ++k) {
    const Rational_point from = pool_direction(rng), x = pool_direction(rng), to = pool_direction(rng);
    CAPTURE(to_string(from), to_string(x), to_string(to));
    CHECK(Direction::is_strictly_between(direction_of(from), direction_of(x), direction_of(to)) ==
          strictly_between(from, x, to));
  }
}

TEST_CASE("Arc::contains honours the arc's ends", "[properties][arc]") {
  Rng rng(seed_for(14, 0));
  const Arc::Ends all_ends[] = {Arc::Ends::open, Arc::Ends::closed_begin, Arc::Ends::closed};
  for (int k = 0; k < 3000; ++k) {
    const Rational_point b = pool_direction(rng), e = pool_direction(rng), x = pool_direction(rng);
    const Arc::Ends ends = all_ends[uniform_below(rng, 3)];
    CAPTURE(to_string(b), to_string(e), to_string(x), static_cast<int>(ends));
    const Arc arc(direction_of(b), direction_of(e), ends);
    const bool same_ends = compare_angles(b, e) == 0;
    const bool at_begin = compare_angles(x, b) == 0;
    const bool at_end = compare_angles(x, e) == 0;
    bool expected;
    if (same_ends) {
      expected = ends == Arc::Ends::closed ? at_begin : ends == Arc::Ends::closed_begin ? true : !at_begin;
    } else {
      expected = strictly_between(b, x, e) || (at_begin && ends != Arc::Ends::open) ||
                 (at_end && ends == Arc::Ends::closed);
    }
    CHECK(arc.contains(direction_of(x)) == expected);
    if (same_ends) {
      CHECK(arc.is_point() == (ends == Arc::Ends::closed));
      CHECK(arc.is_full_circle() == (ends == Arc::Ends::closed_begin));
      if (ends == Arc::Ends::closed) CHECK(arc.width_degrees() == 0);
      if (ends == Arc::Ends::closed_begin) CHECK(arc.width_degrees() == 360);
    } else {
      CHECK_FALSE(arc.is_point());
      CHECK_FALSE(arc.is_full_circle());
      double w = angle_degrees(e) - angle_degrees(b);
      if (w <= 0) w += 360;
      CHECK(arc.width_degrees() == Approx(w).margin(1e-12));
    }
  }
  CHECK(Arc::full_circle().is_full_circle());
  CHECK(Arc::full_circle().contains(Direction(Rational(-1), Rational(-1))));
}

TEST_CASE("convex_hull matches a brute-force O(n^3) hull, with collinear and repeated points", "[properties][hull]") {
  for (std::uint64_t index = 0; index < 600; ++index) {
    const std::uint64_t seed = seed_for(15, index);
    CAPTURE(seed);
    Rng rng(seed);
    const auto n = static_cast<std::size_t>(uniform_int(rng, 0, 30));
    const std::int64_t range = index % 2 ? 3 : uniform_int(rng, 1, 1000);
    const std::vector<Rational_point> points = random_point_set(rng, n, range);
    INFO(to_string(points));
    const std::vector<Rational_point> expected = brute_force_hull(points);
    const std::vector<Rational_point> got = convex_hull(points);
    INFO("expected " << to_string(expected) << "\ngot " << to_string(got));
    CHECK(got == expected);
    CHECK(simple_convex_hull(points) == expected);  // the test support's own hull too
    if (expected.size() >= 3) {
      for (int k = 0; k < 30; ++k) {
        Rational_point q{ratio(uniform_int(rng, -range - 1, range + 1), uniform_int(rng, 1, 3)),
                         ratio(uniform_int(rng, -range - 1, range + 1), uniform_int(rng, 1, 3))};
        if (k < 5 && !points.empty()) q = points[uniform_below(rng, points.size())];
        // Brute force: strictly left of every edge is inside; on an edge's
        // closed segment is on the boundary (of the first such edge).
        const std::size_t h = expected.size();
        bool inside = true;
        std::size_t boundary_edge = h;
        for (std::size_t i = 0; i < h; ++i) {
          const Rational_point& a = expected[i];
          const Rational_point& b = expected[(i + 1) % h];
          const int side = sgn(orientation(a, b, q));
          if (side <= 0) inside = false;
          if (side == 0 && boundary_edge == h && sgn(dot(q - a, b - a)) >= 0 && dot(q - a, b - a) <= dot(b - a, b - a))
            boundary_edge = i;
        }
        CAPTURE(to_string(q));
        const Hull_location location = locate_in_convex(expected, q);
        if (inside) {
          CHECK(location.kind == Hull_location::Kind::inside);
        } else if (boundary_edge < h) {
          REQUIRE(location.kind == Hull_location::Kind::on_boundary);
          // A vertex lies on two edges: either index is right.
          const std::size_t e = location.edge;
          REQUIRE(e < h);
          const Rational_point& a = expected[e];
          const Rational_point& b = expected[(e + 1) % h];
          CHECK(sgn(orientation(a, b, q)) == 0);
          CHECK(sgn(dot(q - a, b - a)) >= 0);
          CHECK(dot(q - a, b - a) <= dot(b - a, b - a));
        } else {
          CHECK(location.kind == Hull_location::Kind::outside);
        }
      }
    }
  }
}
