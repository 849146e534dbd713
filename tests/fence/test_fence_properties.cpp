// Property tests of the fence designer against an independent oracle.
//
// fence_oracle.h: the oracle's own push function (exact hull and stable-edge
// classification, angles in doubles, cross-checked against a sampled radius
// function) and a breadth-first search over resting sets with push
// directions on a fine grid. belt_simulation.h: a sampled belt simulation
// with every fence perturbed within its tolerance. Neither reads the
// library's fence code; both are written from MODEL.md sections 2, 3 and 5.
//
// On seeded random parts (convex and star-shaped, 3..12 vertices, random
// center of mass inside the hull, 2..8 stable orientations):
// - design_fences returns a design (or no_design where the grid oracle also
//   finds none); its length is at most the grid oracle's, and equal to it
//   when every tolerance exceeds twice the grid step (then rounding each
//   fence to the nearest grid direction keeps the design working);
// - the design passes its verification, its push directions lie in their
//   walls' ranges and inside their admissible intervals, its resting sets
//   and final orientations agree with the oracle's, and the belt simulation
//   (thousands of initial orientations, fences perturbed within +-0.9 of
//   their tolerances) ends every part in a final orientation;
// - the same for push plans (Fence_options::unconstrained);
// - verify_fence_design rejects designs broken on purpose.
// Every failure message names the part's seed, outline and center of mass.

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "belt_simulation.h"
#include "fence_oracle.h"
#include "partfeed/direction.h"
#include "partfeed/errors.h"
#include "partfeed/fence_design.h"
#include "partfeed/part.h"
#include "partfeed/push_function.h"
#include "partfeed/rational.h"
#include "support/random_parts.h"

using namespace partfeed;
using namespace partfeed::test;

namespace {

// Grid step of the oracle (degrees). Designs whose smallest tolerance exceeds
// twice this must have exactly the grid oracle's length.
constexpr double grid_step = 0.1;
constexpr double angle_tolerance_degrees = 1e-7;

std::uint64_t seed_for(std::uint64_t family, std::uint64_t index) {
  std::uint64_t z = 0xfe9ce0a4c1e5eedULL + family * 0x9E3779B97F4A7C15ULL + index * 0xD1B54A32D192ED03ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::string to_string(const Rational_point& p) { return "(" + p.x.get_str() + ", " + p.y.get_str() + ")"; }

std::string to_string(const std::vector<Rational_point>& points) {
  std::string s = "[";
  for (std::size_t i = 0; i < points.size(); ++i) s += (i ? ", " : "") + to_string(points[i]);
  return s + "]";
}

template <class T>
std::string list(const std::vector<T>& values) {
  std::ostringstream out;
  out.precision(12);
  out << "[";
  for (std::size_t i = 0; i < values.size(); ++i) out << (i ? ", " : "") << values[i];
  out << "]";
  return out.str();
}

struct Random_part {
  std::uint64_t seed = 0;
  std::string kind;
  std::vector<Rational_point> outline;
  Rational_point center_of_mass;

  std::string describe() const {
    return "seed " + std::to_string(seed) + " (" + kind + "), outline " + to_string(outline) +
           ", center of mass " + to_string(center_of_mass);
  }
};

// The part of a seed: convex (even draws) or star-shaped, 3..12 vertices,
// integer or rational coordinates, random center of mass inside the hull.
Random_part make_part(std::uint64_t seed) {
  Rng rng(seed);
  Random_part p;
  p.seed = seed;
  const Grid grid = bernoulli(rng, 1, 3) ? Grid::rational : Grid::integer;
  if (bernoulli(rng, 1, 2)) {
    const auto max_vertices = static_cast<std::size_t>(uniform_int(rng, 3, 12));
    p.kind = std::string("random_convex_polygon, max ") + std::to_string(max_vertices) + " vertices, " +
             (grid == Grid::rational ? "rational" : "integer");
    p.outline = random_convex_polygon(rng, max_vertices, grid);
  } else {
    const auto vertices = static_cast<std::size_t>(uniform_int(rng, 4, 12));
    p.kind = std::string("random_star_polygon, ") + std::to_string(vertices) + " vertices, " +
             (grid == Grid::rational ? "rational" : "integer");
    p.outline = random_star_polygon(rng, vertices, grid);
  }
  p.center_of_mass = random_point_inside_hull(rng, p.outline);
  return p;
}

// `count` parts of a family with 2..8 stable orientations (by the oracle's
// own push function).
std::vector<Random_part> random_parts(std::uint64_t family, std::size_t count) {
  std::vector<Random_part> parts;
  for (std::uint64_t index = 0; parts.size() < count; ++index) {
    Random_part p = make_part(seed_for(family, index));
    Numeric_push numeric(p.outline, p.center_of_mass);
    if (numeric.size() >= 2 && numeric.size() <= 8) parts.push_back(p);
  }
  return parts;
}

// Counter-clockwise extent from a to b in [0, 360).
double ccw(double a, double b) { return normalized_degrees(b - a); }

double smallest_tolerance(const Fence_design& design) {
  double t = 360;
  for (const Fence& f : design.fences) t = std::min(t, f.tolerance_degrees);
  return t;
}

std::vector<double> push_directions(const std::vector<Fence>& fences) {
  std::vector<double> psi;
  for (const Fence& f : fences) psi.push_back(f.push_direction_degrees);
  return psi;
}

std::vector<Wall> walls_of(const std::vector<Fence>& fences) {
  std::vector<Wall> walls;
  for (const Fence& f : fences) walls.push_back(f.wall);
  return walls;
}

std::string describe_design(const Fence_design& design) {
  std::ostringstream out;
  out.precision(12);
  out << "design: " << design.fences.size() << " fences, final " << design.final_orientation << ", finals "
      << list(design.verification.final_orientations) << ", symmetry " << design.symmetry_order
      << ", verification " << (design.verification.passed ? "passed" : "FAILED") << ": "
      << design.verification.message << "\n";
  for (const Fence& f : design.fences)
    out << "  fence " << f.index << " " << wall_name(f.wall) << " psi " << f.push_direction_degrees << " f "
        << f.fence_angle_degrees << " admissible (" << f.admissible_low_degrees << ", " << f.admissible_high_degrees
        << ") tolerance " << f.tolerance_degrees << " tail margin " << f.tail_margin_degrees << " resting "
        << list(f.resting_orientations) << "\n";
  return out.str();
}

std::string describe_grid(const Grid_design& g) {
  std::ostringstream out;
  out.precision(12);
  if (!g.found) {
    out << "grid oracle: no design (" << (g.exhausted ? "exhausted" : "not exhausted") << ", " << g.states_visited
        << " states)";
    return out.str();
  }
  out << "grid oracle: " << g.fence_count << " fences, psi " << list(g.push_directions_degrees) << ", walls [";
  for (std::size_t i = 0; i < g.walls.size(); ++i) out << (i ? ", " : "") << wall_name(g.walls[i]);
  out << "], " << g.states_visited << " states";
  return out.str();
}

void set_push_direction(Fence& f, const Direction& psi, bool push_plan) {
  f.push_direction = psi;
  f.push_direction_degrees = psi.degrees();
  f.fence_angle_degrees = push_plan ? f.push_direction_degrees : f.push_direction_degrees - 270.0;
}

void set_push_direction(Fence& f, double psi_degrees, bool push_plan) {
  set_push_direction(f, Direction::from_degrees(normalized_degrees(psi_degrees), 1e-10), push_plan);
}

// 1-based resting sets as the library reports them.
std::vector<int> one_based(const std::vector<std::size_t>& set) {
  std::vector<int> out;
  for (std::size_t j : set) out.push_back(static_cast<int>(j) + 1);
  return out;
}

std::vector<int> sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// Checks of one returned design that do not depend on the oracle's length.
void check_design_structure(const Numeric_push& numeric, const Push_function& push, const Fence_design& design,
                            const Fence_options& options, bool push_plan) {
  const std::size_t m = design.fences.size();
  REQUIRE(m >= 1);
  CHECK(design.verification.passed);
  CHECK(design.symmetry_order == numeric.symmetry_order());
  const Fence_verification again = verify_fence_design(push, design.fences, options);
  INFO("re-verification: " << again.message);
  CHECK(again.passed);

  const double lower = std::max(options.min_fence_angle_degrees, std::atan(options.fence_friction) * 180.0 / 3.141592653589793238462643383279);
  for (std::size_t i = 0; i < m; ++i) {
    const Fence& f = design.fences[i];
    INFO("fence " << i + 1);
    CHECK(f.index == static_cast<int>(i) + 1);
    CHECK(std::fabs(f.push_direction.degrees() - f.push_direction_degrees) < 1e-9);
    CHECK(circular_distance_degrees(f.admissible_low.degrees(), f.admissible_low_degrees) < 1e-9);
    CHECK(circular_distance_degrees(f.admissible_high.degrees(), f.admissible_high_degrees) < 1e-9);
    const double psi = f.push_direction_degrees;
    if (push_plan && i == 0) {
      // The first push is free: its interval is the whole circle (reported
      // as low == high, the circle minus one point, with tolerance 180).
      CHECK(f.wall == Wall::none);
      CHECK(f.admissible_low == f.admissible_high);
      CHECK(f.tolerance_degrees == Approx(180.0));
      continue;
    }
    // psi strictly inside (low, high), counter-clockwise, and the tolerance
    // is the distance to the nearer end.
    const double width = ccw(f.admissible_low_degrees, f.admissible_high_degrees);
    const double offset = ccw(f.admissible_low_degrees, psi);
    CHECK(offset > 0);
    CHECK(offset < width);
    CHECK(Direction::is_strictly_between(f.admissible_low, f.push_direction, f.admissible_high));
    CHECK(f.tolerance_degrees > 0);
    CHECK(std::fabs(f.tolerance_degrees - std::min(offset, width - offset)) < 1e-6);
    if (push_plan) {
      CHECK(f.wall == Wall::none);
      continue;
    }
    // Wall and range rules.
    REQUIRE(f.wall != Wall::none);
    CHECK(wall_of_push(psi) == f.wall);
    CHECK(std::fabs(f.fence_angle_degrees - (psi - 270.0)) < 1e-9);
    CHECK(std::fabs(f.fence_angle_degrees) > lower);
    CHECK(std::fabs(f.fence_angle_degrees) < options.max_fence_angle_degrees);
    // The admissible interval lies within the wall's range.
    const double wall_begin = f.wall == Wall::left ? 270.0 : 180.0;
    CHECK(ccw(wall_begin, f.admissible_low_degrees) < 90.0 + 1e-9);
    CHECK(ccw(wall_begin, f.admissible_low_degrees) + width <= 90.0 + 1e-9);
  }

  // Resting sets and final orientations against the oracle's propagation.
  double boundary = 360;
  const auto sets = resting_sets(numeric, push_directions(design.fences), walls_of(design.fences), push_plan, &boundary);
  INFO("oracle resting sets (smallest boundary distance " << boundary << ")");
  REQUIRE(sets.size() == m);
  REQUIRE(design.verification.resting.size() == m);
  // The library's resting sets are over every admissible setting of the
  // fences: they contain the sets at the fences as set, and equal the
  // oracle's union over the intervals.
  std::vector<double> low, high;
  for (const Fence& f : design.fences) {
    low.push_back(f.admissible_low_degrees);
    high.push_back(f.admissible_high_degrees);
  }
  const auto interval_sets =
      interval_resting_sets(numeric, push_directions(design.fences), low, high, walls_of(design.fences), push_plan);
  for (std::size_t i = 0; i < m; ++i) {
    INFO("fence " << i + 1 << ": oracle as set " << list(one_based(sets[i])) << ", over the intervals "
                  << list(one_based(interval_sets[i])));
    const std::vector<int> reported = sorted(design.fences[i].resting_orientations);
    for (int j : one_based(sets[i])) CHECK(std::binary_search(reported.begin(), reported.end(), j));
    CHECK(reported == one_based(interval_sets[i]));
    CHECK(sorted(design.verification.resting[i]) == reported);
  }
  const std::vector<int>& finals = design.verification.final_orientations;
  REQUIRE(!finals.empty());
  CHECK(std::find(finals.begin(), finals.end(), design.final_orientation) != finals.end());
  for (std::size_t j : sets.back())
    CHECK(std::find(finals.begin(), finals.end(), static_cast<int>(j) + 1) != finals.end());
  for (int a : finals)
    for (int b : finals)
      CHECK(numeric.equivalent(static_cast<std::size_t>(a - 1), static_cast<std::size_t>(b - 1)));
  REQUIRE(design.final_orientation >= 1);
  REQUIRE(static_cast<std::size_t>(design.final_orientation) <= numeric.size());
  CHECK(circular_distance_degrees(design.final_contact_normal.degrees(),
                                  numeric.stable_degrees()[static_cast<std::size_t>(design.final_orientation - 1)]) <
        angle_tolerance_degrees);
  CHECK(design.smallest_margin_degrees <= smallest_tolerance(design) + 1e-9);
  CHECK(design.smallest_margin_degrees > 0);
}

struct Comparison_counts {
  std::size_t parts = 0, designed = 0, no_design = 0, equal = 0, shorter_small_tolerance = 0;
  std::size_t grid_none_small_tolerance = 0, refined = 0;
  std::size_t histogram[12] = {};
  double library_seconds = 0, oracle_seconds = 0, simulation_seconds = 0;
  double slowest_library_seconds = 0;
  std::uint64_t slowest_seed = 0;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One part: the library's design against the oracle.
void compare_with_oracle(const Random_part& p, const Fence_options& options, Oracle_mode mode,
                         Comparison_counts& counts) {
  const bool push_plan = mode == Oracle_mode::push_plan;
  INFO(p.describe());
  CAPTURE(p.seed);
  const Part part(p.outline, p.center_of_mass);
  const Push_function push(part);
  const Numeric_push numeric(p.outline, p.center_of_mass);
  INFO(numeric.describe());
  REQUIRE(push.size() == numeric.size());

  Grid_oracle_options grid_options;
  grid_options.mode = mode;
  grid_options.grid_step_degrees = grid_step;
  grid_options.min_fence_angle_degrees = options.min_fence_angle_degrees;
  grid_options.max_fence_angle_degrees = options.max_fence_angle_degrees;
  grid_options.fence_friction = options.fence_friction;
  auto clock = std::chrono::steady_clock::now();
  const Grid_design grid = grid_fence_search(numeric, grid_options);
  counts.oracle_seconds += seconds_since(clock);
  INFO(describe_grid(grid));
  if (grid.found) {
    // The oracle's own design orients under the oracle's simulation.
    CHECK(orients(numeric, grid.push_directions_degrees, grid.walls, push_plan));
  } else {
    CHECK(grid.exhausted);
  }

  Fence_design design;
  clock = std::chrono::steady_clock::now();
  REQUIRE_NOTHROW(design = design_fences(push, options));
  const double library_seconds = seconds_since(clock);
  counts.library_seconds += library_seconds;
  if (library_seconds > counts.slowest_library_seconds) {
    counts.slowest_library_seconds = library_seconds;
    counts.slowest_seed = p.seed;
  }
  INFO(describe_design(design));
  ++counts.parts;
  if (design.status == Fence_design::Status::no_design) {
    ++counts.no_design;
    INFO("no_design: " << design.reason);
    CHECK(!grid.found);
    return;
  }
  ++counts.designed;
  check_design_structure(numeric, push, design, options, push_plan);

  const std::size_t m = design.fences.size();
  ++counts.histogram[std::min<std::size_t>(m, 11)];
  const double tolerance = smallest_tolerance(design);
  CAPTURE(m, tolerance);
  if (grid.found) {
    // Shortest: no grid design is shorter.
    CHECK(m <= grid.fence_count);
    if (tolerance > 2 * grid_step) CHECK(m == grid.fence_count);
    if (m == grid.fence_count) ++counts.equal;
    else {
      ++counts.shorter_small_tolerance;
      std::cout << "library shorter than the grid: seed " << p.seed << " (" << p.kind << "), " << m << " vs " << grid.fence_count
                << " fences, smallest tolerance " << tolerance << "\n";
    }
  } else {
    // The library found a design the grid cannot see: only possible when
    // some interval is narrower than the grid.
    CHECK(tolerance <= 2 * grid_step);
    ++counts.grid_none_small_tolerance;
    std::cout << "grid finds none: seed " << p.seed << " (" << p.kind << "), library " << m << " fences, smallest tolerance " << tolerance
              << "\n";
  }

  if ((!grid.found || grid.fence_count > m) && tolerance / 2.5 >= 0.002) {
    // The library's design has an interval narrower than the grid: a grid
    // fine enough for it must find a design of the same length.
    Grid_oracle_options fine = grid_options;
    fine.grid_step_degrees = tolerance / 2.5;
    const Grid_design refined = grid_fence_search(numeric, fine);
    INFO("refined " << describe_grid(refined) << " (step " << fine.grid_step_degrees << ")");
    REQUIRE(refined.found);
    CHECK(refined.fence_count == m);
    CHECK(orients(numeric, refined.push_directions_degrees, refined.walls, push_plan));
    ++counts.refined;
  }

  clock = std::chrono::steady_clock::now();
  const Belt_check belt = check_design_on_belt(numeric, design, push_plan, 3600, 720, 16, p.seed);
  counts.simulation_seconds += seconds_since(clock);
  INFO("belt simulation: " << belt.message << " (" << belt.patterns << " patterns, " << belt.samples
                           << " parts, smallest boundary distance " << belt.smallest_boundary_distance << ")");
  CHECK(belt.passed);
}

void print_counts(const char* what, const Comparison_counts& c, double seconds) {
  std::cout << what << ": " << c.parts << " parts, " << c.designed << " designed, " << c.no_design
            << " no_design; oracle length equal " << c.equal << ", library shorter (small tolerance) "
            << c.shorter_small_tolerance << ", grid none (small tolerance) " << c.grid_none_small_tolerance
            << ", confirmed on a finer grid " << c.refined << "; fence counts:";
  for (std::size_t i = 1; i < 12; ++i)
    if (c.histogram[i]) std::cout << " " << i << (i == 11 ? "+" : "") << "x" << c.histogram[i];
  std::cout << "; " << seconds << " s (design_fences " << c.library_seconds << " s, grid oracle " << c.oracle_seconds
            << " s, belt simulation " << c.simulation_seconds << " s; slowest design " << c.slowest_library_seconds
            << " s, seed " << c.slowest_seed << ")\n";
}

}  // namespace

TEST_CASE("oracle: its push function agrees with Push_function and with a sampled radius function",
          "[fence][oracle]") {
  for (const Random_part& p : random_parts(1, 200)) {
    INFO(p.describe());
    CAPTURE(p.seed);
    const Part part(p.outline, p.center_of_mass);
    const Push_function push(part);
    const Numeric_push numeric(p.outline, p.center_of_mass);
    INFO(numeric.describe());
    REQUIRE(push.size() == numeric.size());
    CHECK(push.symmetry_order() == numeric.symmetry_order());
    for (std::size_t j = 0; j < numeric.size(); ++j) {
      const Stable_orientation& s = push.stable_orientations()[j];
      CHECK(circular_distance_degrees(s.contact_normal.degrees(), numeric.stable_degrees()[j]) < angle_tolerance_degrees);
      CHECK(circular_distance_degrees(s.basin.begin().degrees(), numeric.basin_begin_degrees()[j]) <
            angle_tolerance_degrees);
      CHECK(circular_distance_degrees(s.basin.end().degrees(), numeric.basin_end_degrees()[j]) <
            angle_tolerance_degrees);
      // Points just inside the basin map to the stable orientation.
      const double b = numeric.basin_begin_degrees()[j];
      const double width = ccw(b, numeric.basin_end_degrees()[j]);
      for (double frac : {1e-6, 0.25, 0.5, 0.75, 1 - 1e-6})
        CHECK(numeric.push_index(b + frac * width) == j);
    }
    // Sampled radius function: every sampled local minimum is within two
    // samples of a stable orientation, and every stable orientation whose
    // basin spans many samples is seen.
    const std::size_t samples = 1 << 16;
    const double step = 360.0 / samples;
    const std::vector<double> minima = numeric.sampled_minima_degrees(samples);
    for (double s : minima) {
      double best = 360;
      for (double t : numeric.stable_degrees()) best = std::min(best, circular_distance_degrees(s, t));
      CHECK(best < 2 * step);
    }
    for (std::size_t j = 0; j < numeric.size(); ++j) {
      const double t = numeric.stable_degrees()[j];
      if (circular_distance_degrees(t, numeric.basin_begin_degrees()[j]) < 8 * step ||
          circular_distance_degrees(t, numeric.basin_end_degrees()[j]) < 8 * step)
        continue;
      double best = 360;
      for (double s : minima) best = std::min(best, circular_distance_degrees(s, t));
      CHECK(best < 2 * step);
    }
  }
}

TEST_CASE("oracle: the seed's example part", "[fence][oracle]") {
  const std::vector<Rational_point> outline = {{0, 0}, {1950, 0}, {1250, 3250}, {575, 3250}, {0, 2625}};
  const Rational_point com{650, 1300};
  const Numeric_push numeric(outline, com);
  INFO(numeric.describe());
  // The published design f = 30.0, -41.9, -27.9, -57.2 (met f4 first).
  const std::vector<double> published = {300.0, 228.1, 242.1, 212.8};
  const std::vector<Wall> walls = {Wall::left, Wall::right, Wall::right, Wall::right};
  CHECK(orients(numeric, published, walls, false));
  const Belt_run run = run_belt(numeric, published, walls, false, 36000);
  std::size_t reached = 0;
  for (std::size_t c : run.final_counts) reached += c ? 1 : 0;
  CHECK(reached == 1);
  // With the true area centroid the same design leaves two orientations.
  const Part centroid_part(outline);
  const Numeric_push centroid(outline, centroid_part.area_centroid());
  const auto sets = resting_sets(centroid, published, walls, false);
  CHECK(sets.back().size() == 2);

  // No 3-fence design exists; the grid finds 4 fences, and so must the library.
  const Grid_design grid = grid_fence_search(numeric);
  INFO(describe_grid(grid));
  REQUIRE(grid.found);
  CHECK(grid.fence_count == 4);
  const Part part(outline, com);
  const Push_function push(part);
  const Fence_design design = design_fences(push);
  INFO(describe_design(design));
  REQUIRE(design.status == Fence_design::Status::designed);
  CHECK(design.fences.size() == 4);
  check_design_structure(numeric, push, design, Fence_options(), false);
  const Belt_check belt = check_design_on_belt(numeric, design, false);
  INFO(belt.message);
  CHECK(belt.passed);
}

TEST_CASE("fence designs on symmetric parts agree with the grid oracle", "[fence][property][symmetry]") {
  // Orienting up to symmetry: rectangles and parallelograms (2-fold),
  // squares (4-fold), regular polygons rounded to 6 decimals (n-fold to
  // within the symmetry tolerance), and near-symmetric variants.
  std::vector<Random_part> parts;
  auto add = [&](std::string name, std::vector<Rational_point> outline, Rational_point com) {
    Random_part p;
    p.kind = std::move(name);
    p.outline = std::move(outline);
    p.center_of_mass = com;
    parts.push_back(p);
  };
  add("rectangle 300 x 100", {{0, 0}, {300, 0}, {300, 100}, {0, 100}}, {150, 50});
  add("square 100", {{0, 0}, {100, 0}, {100, 100}, {0, 100}}, {50, 50});
  add("parallelogram", {{0, 0}, {300, 0}, {380, 100}, {80, 100}}, {190, 50});
  add("rectangle, center of mass off by 1/1000", {{0, 0}, {300, 0}, {300, 100}, {0, 100}},
      {Rational(150001, 1000), 50});
  add("rectangle with a corner cut", {{0, 0}, {300, 0}, {300, 80}, {280, 100}, {0, 100}}, {150, 50});
  for (int n = 3; n <= 8; ++n) {
    add("regular " + std::to_string(n) + "-gon, 6 decimals", regular_polygon_6dp(n, 1000, 7), {0, 0});
    add("regular " + std::to_string(n) + "-gon, center of mass off center", regular_polygon_6dp(n, 1000, 0),
        {Rational(37, 1), Rational(-11, 1)});
  }
  Comparison_counts counts;
  const auto start = std::chrono::steady_clock::now();
  for (const Random_part& p : parts) {
    const Numeric_push numeric(p.outline, p.center_of_mass);
    INFO(p.kind << ": " << numeric.size() << " stable orientations, symmetry " << numeric.symmetry_order());
    compare_with_oracle(p, Fence_options(), Oracle_mode::fences, counts);
  }
  print_counts("symmetric parts", counts, seconds_since(start));
}

TEST_CASE("fence designs on random parts agree with the grid oracle and the belt simulation", "[fence][property]") {
  const auto start = std::chrono::steady_clock::now();
  Comparison_counts counts;
  for (const Random_part& p : random_parts(2, 300)) compare_with_oracle(p, Fence_options(), Oracle_mode::fences, counts);
  print_counts("fence designs", counts, seconds_since(start));
  // The comparison is meaningful: most designs have wide tolerances.
  CHECK(counts.equal * 2 > counts.parts);
}

TEST_CASE("fence designs under fence-angle limits agree with the grid oracle", "[fence][property]") {
  {
    const auto start = std::chrono::steady_clock::now();
    Comparison_counts counts;
    Fence_options options;
    options.min_fence_angle_degrees = 20;
    options.max_fence_angle_degrees = 70;
    for (const Random_part& p : random_parts(3, 40)) compare_with_oracle(p, options, Oracle_mode::fences, counts);
    print_counts("fence designs, 20 < |f| < 70", counts, seconds_since(start));
  }
  {
    const auto start = std::chrono::steady_clock::now();
    Comparison_counts counts;
    Fence_options options;
    options.fence_friction = 0.3;  // |f| > atan(0.3) = 16.7 degrees
    options.max_fence_angle_degrees = 80;
    for (const Random_part& p : random_parts(6, 30)) compare_with_oracle(p, options, Oracle_mode::fences, counts);
    print_counts("fence designs, friction 0.3, |f| < 80", counts, seconds_since(start));
  }
}

TEST_CASE("fence designs with a minimum tolerance", "[fence][property]") {
  // Constraints can only lengthen a design; every tolerance and tail margin
  // exceeds the minimum; the belt simulation still orients every part.
  std::size_t designed = 0, longer = 0;
  for (const Random_part& p : random_parts(7, 30)) {
    INFO(p.describe());
    CAPTURE(p.seed);
    const Part part(p.outline, p.center_of_mass);
    const Push_function push(part);
    const Numeric_push numeric(p.outline, p.center_of_mass);
    Fence_options options;
    options.min_tolerance_degrees = 3;
    const Fence_design plain = design_fences(push);
    const Fence_design design = design_fences(push, options);
    INFO(describe_design(design));
    if (design.status != Fence_design::Status::designed) continue;
    ++designed;
    REQUIRE(plain.status == Fence_design::Status::designed);
    CHECK(design.fences.size() >= plain.fences.size());
    if (design.fences.size() > plain.fences.size()) ++longer;
    check_design_structure(numeric, push, design, options, false);
    for (const Fence& f : design.fences) {
      CHECK(f.tolerance_degrees > 3);
      CHECK(f.tail_margin_degrees > 3);
    }
    CHECK(design.smallest_margin_degrees > 3);
    const Belt_check belt = check_design_on_belt(numeric, design, false, 3600, 720, 16, p.seed);
    INFO("belt simulation: " << belt.message);
    CHECK(belt.passed);
  }
  std::cout << "minimum tolerance 3: " << designed << " designed, " << longer << " longer than without\n";
  CHECK(designed > 10);
}

TEST_CASE("push plans on random parts agree with the grid oracle", "[fence][property][push_plan]") {
  const auto start = std::chrono::steady_clock::now();
  Comparison_counts counts;
  Fence_options options;
  options.unconstrained = true;
  for (const Random_part& p : random_parts(4, 80)) compare_with_oracle(p, options, Oracle_mode::push_plan, counts);
  print_counts("push plans", counts, seconds_since(start));
  CHECK(counts.equal * 2 > counts.parts);
}

TEST_CASE("verify_fence_design rejects designs broken on purpose", "[fence][verifier]") {
  struct Tally {
    std::size_t outside_high = 0, outside_high_still_orients = 0;
    std::size_t moved = 0, moved_interval = 0, mirrored = 0, reversed = 0, reversed_still_orients = 0;
    std::size_t truncated = 0, reversed_accepted = 0;
  } tally;
  for (const Random_part& p : random_parts(5, 80)) {
    INFO(p.describe());
    CAPTURE(p.seed);
    const Part part(p.outline, p.center_of_mass);
    const Push_function push(part);
    const Numeric_push numeric(p.outline, p.center_of_mass);
    const Fence_design design = design_fences(push);
    if (design.status != Fence_design::Status::designed) continue;
    INFO(describe_design(design));
    const std::size_t m = design.fences.size();
    REQUIRE(verify_fence_design(push, design.fences).passed);

    // (a1) psi just outside its admissible interval (beyond the high end),
    // the interval unchanged: the fence contradicts its own interval.
    for (std::size_t i = 0; i < m; ++i) {
      std::vector<Fence> fences = design.fences;
      set_push_direction(fences[i], fences[i].admissible_high + Direction::from_degrees(1e-6, 1e-9), false);
      const bool still = orients(numeric, push_directions(fences), walls_of(fences), false);
      const Fence_verification v = verify_fence_design(push, fences);
      INFO("(a1) fence " << i + 1 << " psi just above admissible_high -> " << fences[i].push_direction_degrees
                         << "; oracle says it " << (still ? "still orients" : "no longer orients") << "; verifier: "
                         << v.message);
      CHECK_FALSE(v.passed);
      ++tally.outside_high;
      if (still) ++tally.outside_high_still_orients;
    }

    // (a2) psi moved across a basin boundary so that the design no longer
    // orients (by the oracle's simulation): with the interval unchanged, and
    // with the interval moved along (so psi is inside its stated interval).
    for (std::size_t i = 1; i < m; ++i) {
      for (int side : {+1, -1}) {
        const Fence& f = design.fences[i];
        const double from = side > 0 ? f.admissible_high_degrees : f.admissible_low_degrees;
        const double wall_begin = f.wall == Wall::left ? 270.0 : 180.0;
        std::optional<double> broken;
        for (double d = 0.01; d < 90; d += 0.01) {
          const double psi = from + side * d;
          if (wall_of_push(psi) != f.wall || ccw(wall_begin, psi) < 1e-6 || ccw(wall_begin, psi) > 90 - 1e-6) break;
          std::vector<double> psis = push_directions(design.fences);
          psis[i] = normalized_degrees(psi);
          double boundary = 0;
          resting_sets(numeric, psis, walls_of(design.fences), false, &boundary);
          if (boundary > 1e-6 && !orients(numeric, psis, walls_of(design.fences), false)) {
            broken = normalized_degrees(psi);
            break;
          }
        }
        if (!broken) continue;
        {
          std::vector<Fence> fences = design.fences;
          set_push_direction(fences[i], *broken, false);
          const Fence_verification v = verify_fence_design(push, fences);
          INFO("(a2) fence " << i + 1 << " moved to psi " << *broken << " (interval kept); verifier: " << v.message);
          CHECK_FALSE(v.passed);
          ++tally.moved;
        }
        {
          std::vector<Fence> fences = design.fences;
          Fence& g = fences[i];
          const double shift = *broken - g.push_direction_degrees;
          set_push_direction(g, *broken, false);
          g.admissible_low = Direction::from_degrees(normalized_degrees(g.admissible_low_degrees + shift), 1e-10);
          g.admissible_high = Direction::from_degrees(normalized_degrees(g.admissible_high_degrees + shift), 1e-10);
          g.admissible_low_degrees = g.admissible_low.degrees();
          g.admissible_high_degrees = g.admissible_high.degrees();
          const Fence_verification v = verify_fence_design(push, fences);
          INFO("(a2') fence " << i + 1 << " and its interval moved to psi " << *broken << " ("
                              << g.admissible_low_degrees << ", " << g.admissible_high_degrees
                              << "); verifier: " << v.message);
          CHECK_FALSE(v.passed);
          ++tally.moved_interval;
        }
      }
    }

    // (b) psi mirrored to the other wall (540 - psi), the wall unchanged;
    // also with the interval mirrored along.
    for (std::size_t i = 0; i < m; ++i) {
      std::vector<Fence> fences = design.fences;
      const double mirrored = 540.0 - fences[i].push_direction_degrees;
      set_push_direction(fences[i], mirrored, false);
      {
        const Fence_verification v = verify_fence_design(push, fences);
        INFO("(b) fence " << i + 1 << " mirrored to psi " << mirrored << "; verifier: " << v.message);
        CHECK_FALSE(v.passed);
      }
      Fence& g = fences[i];
      const double low = 540.0 - design.fences[i].admissible_high_degrees;
      const double high = 540.0 - design.fences[i].admissible_low_degrees;
      g.admissible_low = Direction::from_degrees(normalized_degrees(low), 1e-10);
      g.admissible_high = Direction::from_degrees(normalized_degrees(high), 1e-10);
      g.admissible_low_degrees = g.admissible_low.degrees();
      g.admissible_high_degrees = g.admissible_high.degrees();
      {
        const Fence_verification v = verify_fence_design(push, fences);
        INFO("(b') fence " << i + 1 << " and its interval mirrored; verifier: " << v.message);
        CHECK_FALSE(v.passed);
      }
      ++tally.mirrored;
      // psi exactly 270 degrees (perpendicular to the belt).
      std::vector<Fence> perpendicular = design.fences;
      set_push_direction(perpendicular[i], Direction(Rational(0), Rational(-1)), false);
      const Fence_verification v = verify_fence_design(push, perpendicular);
      INFO("(b'') fence " << i + 1 << " at psi = 270; verifier: " << v.message);
      CHECK_FALSE(v.passed);
    }

    // (c) fences in reverse order, renumbered.
    if (m >= 3) {
      std::vector<Fence> fences(design.fences.rbegin(), design.fences.rend());
      for (std::size_t i = 0; i < m; ++i) fences[i].index = static_cast<int>(i) + 1;
      const bool still = orients(numeric, push_directions(fences), walls_of(fences), false);
      const Fence_verification v = verify_fence_design(push, fences);
      INFO("(c) reversed; oracle says it " << (still ? "still orients" : "no longer orients") << "; verifier: "
                                           << v.message);
      if (!still) CHECK_FALSE(v.passed);
      else {
        ++tally.reversed_still_orients;
        if (v.passed) ++tally.reversed_accepted;
      }
      ++tally.reversed;
    }

    // (d) the last fence dropped: a shortest design cannot lose a fence.
    if (m >= 2) {
      std::vector<Fence> fences(design.fences.begin(), design.fences.end() - 1);
      const bool still = orients(numeric, push_directions(fences), walls_of(fences), false);
      CHECK_FALSE(still);
      const Fence_verification v = verify_fence_design(push, fences);
      INFO("(d) last fence dropped; verifier: " << v.message);
      CHECK_FALSE(v.passed);
      ++tally.truncated;
    }
  }
  std::cout << "verifier mutations: (a1) " << tally.outside_high << " psi just outside admissible_high ("
            << tally.outside_high_still_orients << " of them still orient), (a2) " << tally.moved
            << " moved across a boundary, " << tally.moved_interval << " with the interval, (b) " << tally.mirrored
            << " mirrored, (c) " << tally.reversed << " reversed (" << tally.reversed_still_orients
            << " still orient at psi as set, " << tally.reversed_accepted << " of those accepted), (d) " << tally.truncated << " truncated\n";
  // The mutations were exercised.
  CHECK(tally.moved >= 20);
  CHECK(tally.reversed >= 10);
  CHECK(tally.reversed > tally.reversed_still_orients);
}
