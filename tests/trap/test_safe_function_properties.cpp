// F_safe from the support cones against the independent brute-force sweep
// (src/trap/safety_sweep.cpp) on seeded random parts: convex, star-shaped
// about a point and combs with deep notches, with centroids and with random
// centers of mass (sometimes outside the part itself).

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <string>
#include <utility>
#include <vector>

#include "partfeed/part_reader.h"
#include "partfeed/safe_function.h"
#include "trap/part_frame.h"
#include "trap/safe_width.h"
#include "trap/star_hull.h"
#include "trap/support_cones.h"
#include "trap/trap_test_parts.h"

using namespace partfeed;
using namespace partfeed::test;

namespace {

constexpr std::uint64_t seed = 20261213;
constexpr double degree = 3.14159265358979323846 / 180;

// F_safe's `width` at alpha (degrees) lies within the sweep's bounds there,
// to `slack` (the caller's INFO names the case).
void check_within_sweep(const trap_check::Outline& sweep, double alpha, double width, double slack) {
  const trap_check::Width_bounds bounds =
      trap_check::sweep_safe_width(sweep, alpha * degree, trap_check::Safety_rule::support_segment);
  INFO("F_safe " << std::setprecision(17) << width << ", sweep [" << bounds.lower << ", " << bounds.upper << "]");
  CHECK(width >= bounds.lower - slack);
  CHECK(width <= bounds.upper + slack);
}

}  // namespace

TEST_CASE("F_safe lies within the sweep's bounds on random parts", "[trap][property]") {
  // 240 parts, 10 orientations each; the bounds are rigorous (sampling only
  // widens them), so the only slack is rounding: 1e-9 of the part's size.
  for (std::size_t i = 0; i < 240; ++i) {
    const Trap_test_part t = trap_test_part(seed, i);
    const Safe_function safe(t.part);
    const trap_check::Outline outline = sweep_outline(t.part);
    const double slack = 1e-9 * t.part.diameter();
    Rng rng(seed + i);
    for (int k = 0; k < 10; ++k) {
      const double alpha = 360 * uniform_unit(rng);
      const double width = safe(alpha);
      INFO(t.description << " at alpha " << alpha);
      check_within_sweep(outline, alpha, width, slack);
    }
  }
}

TEST_CASE("F_safe lies within the sweep's bounds on a sawtooth with many vertices on one ray from C",
          "[trap][property]") {
  // Vertices k u (k = 1 .. 100) on the ray from C = 0 in direction u = (1/3, 1/7), teeth between them, closed
  // round C: the vertices on the ray have one exact direction, but their doubles' angles differ in the last
  // bits, so the star hull's sort by angle in doubles misorders them and its exact insertion gives way to
  // an exact sort (more than four swaps per vertex). Each tooth edge sweeps intervals another edge sweeps
  // too, so the crossings are compared exactly.
  const Rational_point u{Rational(1, 3), Rational(1, 7)}, w{Rational(-1, 7), Rational(1, 3)};
  const auto at = [&](Rational a, Rational b) { return Rational_point{a * u.x + b * w.x, a * u.y + b * w.y}; };
  std::vector<Rational_point> outline;
  const int teeth = 100;
  for (int k = 1; k <= teeth; ++k) {
    outline.push_back(at(k, 0));
    if (k < teeth) outline.push_back(at(Rational(2 * k + 1, 2), Rational(1, 10)));
  }
  for (const auto& [a, b] : {std::pair<int, int>{teeth, -3}, {-3, -3}, {-3, 3}}) outline.push_back(at(a, b));
  const Part part(outline, Rational_point{0, 0});
  const Safe_function safe(part);
  const trap_check::Outline sweep = sweep_outline(part);
  const double slack = 1e-9 * part.diameter();
  for (int k = 0; k < 90; ++k) {
    const double alpha = 2.0 * k + 0.37;
    const double width = safe(alpha);
    INFO("alpha " << alpha);
    check_within_sweep(sweep, alpha, width, slack);
  }
}

TEST_CASE("F_safe of long thin parts lies within the sweep's bounds to 1e-12 of their size", "[trap][property]") {
  // A nonagon with one vertex drawn out 10^3 to 10^9 times (a review's
  // part): rays from C meet its long edges almost edge-on, and the cones'
  // end chords taken from rounded angles made F_safe up to 1.8e-11 of the
  // size too wide at 10^4:1 and 1e-8 at 10^7:1, wider than the part's own
  // extent where it falls. The sweep's bounds already allow 1e-12 of the
  // size for rounding; this allows as much again.
  const std::vector<std::array<double, 2>> nonagon = {
      {-0.52847393348790117, -0.17922200285808446}, {-0.66696159722743642, -0.62538493554290053}, {0, 0},
      {0.24673502961336796, -0.34657768201765482},  {0.51819600040582581, -0.036862843476891352},
      {1.0636270974056277, 0.74047141392910465},    {0.15543735288374436, 1.2181515117797252},
      {-0.26128996958105027, 1.0846507352004657},   {-0.3344768167091654, 0.15398437270147453}};
  Rng rng(seed);
  for (const double aspect : {1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9}) {
    std::vector<Rational_point> outline;
    for (const auto& [x, y] : nonagon) outline.push_back({Rational(x), Rational(y)});
    const double length = 1.7 * aspect;
    outline[2] = {Rational(length * 0.99992), Rational(-length * 0.0124)};
    const Part part(outline);
    const Safe_function safe(part);
    const trap_check::Outline sweep = sweep_outline(part);
    const double slack = 1e-12 * part.diameter();
    for (int k = 0; k < 100; ++k) {
      const double alpha = 180 * uniform_unit(rng);
      const double width = safe(alpha);
      INFO("drawn out " << aspect << " times, at alpha " << std::setprecision(17) << alpha);
      check_within_sweep(sweep, alpha, width, slack);
    }
  }
}

namespace {

trap_detail::Evaluation_shortcuts no_shortcuts() {
  trap_detail::Evaluation_shortcuts none;
  none.skip_far_cones = none.skip_outreached_cones = none.drop_dominated = none.list_per_arc = false;
  return none;
}

// The cones' lists per arc left out: every arc walked.
trap_detail::Evaluation_shortcuts walk_only() {
  trap_detail::Evaluation_shortcuts walk;
  walk.list_per_arc = false;
  return walk;
}

// F_safe at alpha with every shortcut on, with the arcs walked instead of
// listed, and with all shortcuts off: the same value, to the bit.
void expect_same_width(const trap_detail::Cone_index& cones, double alpha) {
  const double all_chords = trap_detail::safe_width(cones, alpha, no_shortcuts()).width;
  CHECK(trap_detail::safe_width(cones, alpha).width == all_chords);
  CHECK(trap_detail::safe_width(cones, alpha, walk_only()).width == all_chords);
}

// The same at `alphas` random orientations.
void expect_shortcuts_change_nothing(const Part& part, Rng& rng, int alphas, const std::string& name) {
  const trap_detail::Cone_index cones(trap_detail::support_cones(trap_detail::build_star_hull(part)));
  for (int k = 0; k < alphas; ++k) {
    const double alpha = 2 * M_PI * uniform_unit(rng);
    INFO(name << " (" << cones.cones.size() << " cones) at alpha " << alpha / degree);
    expect_same_width(cones, alpha);
  }
}

}  // namespace

TEST_CASE("the chords F_safe skips or drops change no value", "[trap][property]") {
  // The evaluation skips the cones that the chord along the track dominates
  // and those (one by one and in runs) that a chord already found reaches
  // beyond, and drops dominated chords before its sweep; with the shortcuts
  // off it adds every cone's chords and sorts them all. Both must give the same
  // value, to the bit: those chords never set h. (Not on parts whose
  // reaches doubles cannot resolve, such as the fuzz finding 10^31 long and
  // 10 wide, which trap design refuses: there both values are rounding.)
  for (std::size_t i = 0; i < 240; ++i) {
    Rng rng(seed + 2000 + i);
    expect_shortcuts_change_nothing(trap_test_part(seed + 2, i).part, rng, 40, "part " + std::to_string(i));
  }
}

TEST_CASE("runs of cones wider than a quarter turn are walked cone by cone", "[trap][property]") {
  // With 33 to 64 cones, a run of 32 can span most of a turn, and the cosine
  // of its first cone no longer bounds the others': such a run must not be
  // passed over as a whole. Star-shaped parts of 14 to 27 vertices have
  // such runs (taking every run for narrow fails 104 of these checks).
  for (std::size_t i = 0; i < 600; ++i) {
    Rng rng(seed + 3000 + i);
    const Part part(random_star_polygon(rng, 14 + uniform_below(rng, 14)));
    expect_shortcuts_change_nothing(part, rng, 100, "star part " + std::to_string(i));
  }
}

namespace {

// Vertices at even steps of the parameter on the ellipse with semi-axes
// 10^6 and 6 10^5, rounded to integers.
std::vector<Rational_point> polygonal_ellipse(std::size_t vertices) {
  std::vector<Rational_point> outline;
  for (std::size_t k = 0; k < vertices; ++k) {
    const double t = 2 * M_PI * static_cast<double>(k) / static_cast<double>(vertices);
    outline.push_back({Rational(static_cast<long>(std::lround(1e6 * std::cos(t)))), Rational(static_cast<long>(std::lround(6e5 * std::sin(t))))});
  }
  return outline;
}

}  // namespace

TEST_CASE("the cones listed per arc of orientations are all that F_safe needs there", "[trap][property]") {
  // On larger parts, where a list leaves out all but a few dozen of
  // thousands of cones: at the ends of every arc, a hair inside and outside
  // them (an alpha that rounds into the arc must find its cones there too),
  // and at random orientations within it. Convex parts with many vertices
  // (polygonal ellipses) have arcs with too many cones to list, walked
  // instead; the checks below see both kinds.
  using trap_detail::Cone_index;
  std::size_t listed = 0, walked = 0;
  for (std::size_t i = 0; i < 12; ++i) {
    Rng rng(seed + 4000 + i);
    const std::size_t vertices = 200 + uniform_below(rng, 1800);
    const Part part = i % 3 == 2 ? Part(polygonal_ellipse(2000 + 100 * i)) : Part(random_star_polygon(rng, vertices));
    const Cone_index cones(trap_detail::support_cones(trap_detail::build_star_hull(part)));
    REQUIRE(cones.arcs.size() == Cone_index::arc_count);
    for (std::size_t a = 0; a < Cone_index::arc_count; ++a) {
      (cones.arcs[a].listed ? listed : walked) += 1;
      const double begin = -M_PI + static_cast<double>(a) * Cone_index::arc_width;
      for (const double alpha : {begin, std::nextafter(begin, -4.0), std::nextafter(begin, 4.0), begin + 1e-12,
                                 begin - 1e-12, begin + Cone_index::arc_width * uniform_unit(rng)}) {
        INFO("part " << i << " (" << cones.cones.size() << " cones), arc " << a << ", alpha " << std::setprecision(17)
                      << alpha);
        expect_same_width(cones, alpha);
      }
    }
  }
  CHECK(listed > 0);
  CHECK(walked > 0);
}

TEST_CASE("parts seen almost edge-on along the track keep every chord that sets F_safe", "[trap][property]") {
  // Two counterexamples a review built. On both the distance from C to the star hull along the track is
  // badly conditioned (an edge seen almost edge-on) and rounding put it above the reaches the evaluation
  // computes: taken as the level below which cones are left out, it left out the cone that sets F_safe.
  // A needle along the track at the end of an arc (the list for arc 45 lacked the cone falling backward;
  // 999390827001731.62 instead of 999390827001914.12 at alpha = 4 degrees less one ulp), and vertices on
  // multiples of 2 degrees with the track on a cone's boundary (the walk, a few units in the last place).
  // Checked at those orientations, a few units in the last place either side, and across their arcs.
  struct Case {
    const char* file;
    double alpha;
  };
  for (const Case& c : {Case{"needle_on_arc_end.json", 0.069813170078773218},
                        Case{"walk_level_ill_conditioned.json", 1.0471975511963785}}) {
    const Part part = load_part(std::string(PARTFEED_TEST_DATA_DIR) + "/trap/" + c.file);
    const trap_detail::Cone_index cones(trap_detail::support_cones(trap_detail::build_star_hull(part)));
    double alpha = c.alpha;
    for (int k = 0; k < 8; ++k) alpha = std::nextafter(alpha, -4.0);
    for (int k = 0; k < 17; ++k, alpha = std::nextafter(alpha, 4.0)) {
      INFO(c.file << " at alpha " << std::setprecision(17) << alpha);
      expect_same_width(cones, alpha);
    }
    for (int k = -200; k <= 200; ++k) {
      INFO(c.file << " at alpha " << std::setprecision(17) << c.alpha + k * 1e-4);
      expect_same_width(cones, c.alpha + k * 1e-4);
    }
  }
}

TEST_CASE("F_safe of a review's parts with ill-conditioned cone ends lies within the sweep's bounds",
          "[trap][property]") {
  // A review of the cones' end chords taken from vertices. C on an edge's line to rounding (within 4e-18
  // and 7e-18 of the size: a triangle, a comb, C given), where a cone narrower than rounding picked a piece
  // whose line its break's direction does not cross: 0 / 0 made a cone end NaN and the evaluation never
  // returned, or a fake chord made F_safe 0.16 of the size too wide. A needle, C given near an edge, 0.94
  // of the size too wide. A centrally symmetric needle (10^9 : 1), whose opposite breaks one ulp apart
  // fell back to the badly conditioned crossing: up to 1.6e-7 too wide. And a gear whose radial edges lie
  // exactly opposite: at their line both ends step, and the chord with both farther limits belongs to no
  // cone: 0.32 of the size too narrow. And another such gear, whose opposite vertices, of different
  // lengths, round to angles an ulp from opposite: its breaks stayed two, and F_safe came out up to 0.18
  // of the size too narrow. (Where C lies on an edge's line to rounding, so does it in the sweep's outline
  // in doubles: there the bounds hold to 1e-9 of the size.) And two parts of a later review whose pieces
  // begin at one rounded angle: a star with an edge pointing at C (a vertex 1e-20 off the ray), and a gear
  // with C 1e-15 off its centre. When the cones took their pieces from the breaks' order, a piece narrower
  // than rounding held over a cone 45 degrees wide: F_safe came out up to 0.33 of the size too narrow.
  // (The wider piece, last in the pieces' order, holds.)
  struct Case {
    const char* file;
    double slack;  // of the size
  };
  for (const Case& c : {Case{"triangle_c_on_edge_line.json", 1e-9}, Case{"comb_c_on_hull_edge_line.json", 1e-9},
                        Case{"needle_c_near_edge.json", 1e-12}, Case{"needle_centrally_symmetric.json", 1e-12},
                        Case{"gear_opposite_radial_edges.json", 1e-12},
                        Case{"gear_rounded_opposite_breaks.json", 1e-12},
                        Case{"star_edge_pointing_at_c.json", 1e-12}, Case{"gear_c_off_centre.json", 1e-12}}) {
    const Part part = load_part(std::string(PARTFEED_TEST_DATA_DIR) + "/trap/" + c.file);
    const Safe_function safe(part);
    const trap_check::Outline sweep = sweep_outline(part);
    const double slack = c.slack * part.diameter();
    for (int k = 0; k < 720; ++k) {
      const double alpha = 0.25 * k + 0.1;
      const double width = safe(alpha);
      INFO(c.file << " at alpha " << std::setprecision(17) << alpha);
      check_within_sweep(sweep, alpha, width, slack);
    }
  }
}

TEST_CASE("F_safe where C lies a hair above an edge agrees with the sweep and varies continuously with the hair",
          "[trap][property]") {
  // A triangle with C 10^-3 to 10^-60 of its size above its base. The curve of a cone with a chord's end on
  // the base, R = x / (p x - k), has p and k near 1 / distance: p x - k lost every digit, and where the curve
  // falls steeply from its low end, its least length x + R rounded an ulp below that end and was not
  // offered. F_safe came out up to 0.18 of the size too wide (from 10^-33 on). Untouched, the part's
  // coordinates in doubles keep C above the base, so the sweep's bounds hold. Turned by an exact rotation,
  // they do not (the sweep then sees C on the base's line), so there F_safe is checked against its own limit:
  // it changes with the square root of the hair, so by 1e-15 of the size at most from 10^-30 on.
  const Rational cos_turn(3, 5), sin_turn(4, 5);
  const auto turned = [&](Rational_point p, int turns) {
    for (int t = 0; t < turns; ++t) {
      Rational x = cos_turn * p.x - sin_turn * p.y, y = sin_turn * p.x + cos_turn * p.y;
      x.canonicalize();
      y.canonicalize();
      p = {x, y};
    }
    return p;
  };
  for (const int turns : {0, 1, 3, 5}) {
    std::vector<double> limit;  // F_safe at the finest hair, per orientation
    for (int digits = 60; digits >= 3; digits -= 3) {
      std::vector<Rational_point> vertices{{Rational(0), Rational(0)}, {Rational(5, 2), Rational(0)},
                                           {Rational(6, 5), Rational(1)}};
      for (auto& v : vertices) v = turned(v, turns);
      const Rational hair("1/1" + std::string(static_cast<std::size_t>(digits), '0'));
      const Part part(vertices, turned({Rational(7, 10), hair}, turns));
      const Safe_function safe(part);
      const trap_check::Outline sweep = sweep_outline(part);
      const double slack = 1e-12 * part.diameter();
      for (int k = 0; k < 360; ++k) {
        const double alpha = 0.5 * k + 0.0731;
        const double width = safe(alpha);
        INFO(turns << " turns, C 1e-" << digits << " above the base, alpha " << std::setprecision(17) << alpha
                   << ": F_safe " << width);
        if (digits == 60) limit.push_back(width);
        if (digits >= 30) CHECK(std::fabs(width - limit[static_cast<std::size_t>(k)]) <= slack);
        if (turns == 0) check_within_sweep(sweep, alpha, width, slack);
      }
    }
  }
}

TEST_CASE("F_safe where C lies within rounding of an edge's line: continuous in C, within the part's extent",
          "[trap][property]") {
  // (A review's parts.) C within 1e-16 of the size of a triangle's base line, and within 4e-18 of a needle's
  // (4e9 long): the base's two vertices are all but opposite seen from C. In the triangle, a sliver of a
  // cone between them (4e-16 wide, narrower than the rounding of its half-turn angles) took the base itself
  // as its far end, crossed along a direction it runs with: F_safe came out 0.12 of the size too wide, and
  // moving C inward by 1e-28 of the size moved F_safe by that much. The sliver now lies on the side
  // the exact predicate gives, with the pieces the breaks' order gives; in the needle that made its end a
  // crossing of a long side seen edge-on, in doubles 2e-7 too far, beyond the part's front. Its ends are now
  // crossed exactly. (The sweep, whose outline in doubles has C on the line, does not decide here.)
  for (const char* file : {"triangle_c_within_rounding_of_base_line.json", "needle_c_within_rounding_of_base_line.json"}) {
    const Part part = load_part(std::string(PARTFEED_TEST_DATA_DIR) + "/trap/" + file);
    const double slack = 1e-12 * part.diameter();
    const Safe_function safe(part);
    const std::vector<std::array<double, 2>> hull = trap_detail::about_center_of_mass(part, part.hull());
    // C moved inward, toward the area centroid, by 10^-24 .. 10^-36 of the way. (Not more: F_safe changes with
    // the square root of C's distance from the line, by 1e-10 of the size when that grows by a fifth.)
    std::vector<Safe_function> moved;
    for (int digits = 24; digits <= 36; digits += 4) {
      const Rational t(Rational(1) / Rational("1" + std::string(static_cast<std::size_t>(digits), '0')));
      const Rational_point& c = part.center_of_mass();
      const Rational_point& inside = part.area_centroid();
      Rational_point towards{c.x + t * (inside.x - c.x), c.y + t * (inside.y - c.y)};
      towards.x.canonicalize();
      towards.y.canonicalize();
      moved.emplace_back(Part(part.vertices(), towards));
    }
    for (int k = 0; k < 720; ++k) {
      const double alpha = 0.25 * k + 0.1;
      const double width = safe(alpha);
      double front = 0, rear = 0;
      for (const auto& v : hull) {
        const double along = std::cos(alpha * degree) * v[0] - std::sin(alpha * degree) * v[1];
        front = std::max(front, along);
        rear = std::max(rear, -along);
      }
      INFO(file << " at alpha " << std::setprecision(17) << alpha << ": F_safe " << width << ", front " << front
                << ", rear " << rear);
      CHECK(width <= std::min(front, rear) + slack);
      for (const Safe_function& other : moved) CHECK(std::fabs(other(alpha) - width) <= slack);
    }
  }
}

TEST_CASE("a fall names the hull vertex that a pass over the hull finds", "[trap][property]") {
  // Safe_function finds the front or rear hull vertex by binary search on
  // the hull's edge directions; a pass over every vertex (largest x along
  // the track, the first in hull order among equal ones) must agree, also
  // where a hull edge stands perpendicular to the track and its two ends
  // tie, to rounding: there, a hair either side and 1 to 3 ulps off; and on
  // a run of hull vertices collinear in doubles.
  std::vector<Part> parts;
  for (std::size_t i = 0; i < 90; ++i) parts.push_back(trap_test_part(seed + 2, i).part);
  for (int n : {7, 200, 3000}) parts.push_back(Part(polygonal_ellipse(n)));
  for (const char* file : {"needle_heptagon.json", "needle_nonagon.json", "needle_on_arc_end.json"})
    parts.push_back(load_part(std::string(PARTFEED_TEST_DATA_DIR) + "/trap/" + file));
  {
    // (A review's.) 401 hull vertices on a parabola of sagitta j^2 / 10^20, exactly convex but collinear in
    // doubles, on a triangle: the binary search lands anywhere in the run, up to 130 vertices off.
    std::vector<Rational_point> parabola;
    for (int j = 200; j >= -200; --j)
      parabola.push_back({Rational(j), Rational(-j * j, 1) / Rational("100000000000000000000") + 1000});
    parabola.push_back({Rational(0), Rational(-1000)});
    parts.push_back(Part(parabola));
  }
  std::size_t falls = 0;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const Part& part = parts[p];
    const Safe_function safe(part);
    const std::vector<std::array<double, 2>> hull = trap_detail::about_center_of_mass(part, part.hull());
    std::vector<double> alphas;
    Rng rng(seed + 5000 + p);
    for (int k = 0; k < 20; ++k) alphas.push_back(360 * uniform_unit(rng));
    for (std::size_t e = 0; e < hull.size() && e < 300; ++e) {
      const auto& a = hull[e];
      const auto& b = hull[(e + 1) % hull.size()];
      const double edge = std::atan2(b[1] - a[1], b[0] - a[0]) / degree;
      for (const double perpendicular : {90 - edge, 270 - edge}) {
        for (const double offset : {0.0, 1e-9, -1e-9, 1e-13, -1e-13}) alphas.push_back(perpendicular + offset);
        double below = perpendicular, above = perpendicular;
        for (int ulp = 0; ulp < 3; ++ulp)
          alphas.push_back(below = std::nextafter(below, -1e3)), alphas.push_back(above = std::nextafter(above, 1e3));
      }
    }
    for (const double alpha : alphas) {
      const Safe_value value = safe.at(alpha);
      const bool forward = value.bound.kind == Safe_bound_kind::fall_forward;
      if (!forward && value.bound.kind != Safe_bound_kind::fall_backward) continue;
      const double turned = std::remainder(alpha, 360.0) * degree;
      const double c = std::cos(turned), s = std::sin(turned), sign = forward ? 1 : -1;
      std::size_t expected = 0;
      double best = -INFINITY;
      for (std::size_t i = 0; i < hull.size(); ++i) {
        const double x = sign * (c * hull[i][0] - s * hull[i][1]);
        if (x > best) best = x, expected = i;
      }
      INFO("part " << p << " (" << hull.size() << " hull vertices) at alpha " << std::setprecision(17) << alpha);
      CHECK(value.bound.hull_vertex == expected);
      ++falls;
    }
  }
  CHECK(falls > 10000);
}

TEST_CASE("F_safe has period 180 degrees on random parts", "[trap][property]") {
  for (std::size_t i = 0; i < 120; ++i) {
    const Trap_test_part t = trap_test_part(seed + 1, i);
    const Safe_function safe(t.part);
    Rng rng(seed + 1000 + i);
    for (int k = 0; k < 10; ++k) {
      const double alpha = 180 * uniform_unit(rng);
      INFO(t.description << " at alpha " << alpha);
      CHECK(safe(alpha + 180) == Approx(safe(alpha)).epsilon(1e-9).margin(1e-9 * t.part.diameter()));
    }
  }
}

TEST_CASE("for convex parts the support-segment and physical rules agree", "[trap][property]") {
  // The seed's rule equals the physical one on convex parts (MODEL.md
  // section 4): the sweep's bounds under the two rules must overlap.
  std::size_t convex_parts = 0;
  for (std::size_t i = 0; convex_parts < 40; ++i) {
    const Trap_test_part t = trap_test_part(seed + 2, i);
    if (t.family != Trap_part_family::convex) continue;
    ++convex_parts;
    const trap_check::Outline outline = sweep_outline(t.part);
    const Safe_function safe(t.part);
    const double slack = 1e-6 * t.part.diameter();
    Rng rng(seed + 2000 + i);
    for (int k = 0; k < 4; ++k) {
      const double alpha = 180 * uniform_unit(rng);
      const auto physical = trap_check::sweep_safe_width(outline, alpha * degree, trap_check::Safety_rule::physical);
      INFO(t.description << " at alpha " << alpha << ": F_safe " << safe(alpha) << ", physical [" << physical.lower
                         << ", " << physical.upper << "]");
      CHECK(safe(alpha) >= physical.lower - slack);
      CHECK(safe(alpha) <= physical.upper + slack);
    }
  }
}

TEST_CASE("on non-convex parts the physical rule never allows less than the seed's", "[trap][property]") {
  for (std::size_t i = 0; i < 60; ++i) {
    const Trap_test_part t = trap_test_part(seed + 3, i);
    if (t.family == Trap_part_family::convex) continue;
    const trap_check::Outline outline = sweep_outline(t.part);
    const Safe_function safe(t.part);
    const double alpha = 7.0 * static_cast<double>(i);
    const auto physical = trap_check::sweep_safe_width(outline, alpha * degree, trap_check::Safety_rule::physical);
    INFO(t.description << " at alpha " << alpha);
    CHECK(physical.upper >= safe(alpha) - 1e-6 * t.part.diameter());
  }
}
