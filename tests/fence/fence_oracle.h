#pragma once
// An independent, brute-force oracle for fence designs (MODEL.md sections 2
// and 3), written without reading the library's fence code.
//
// Numeric_push is its own push function: exact hull (the test support's
// simple_convex_hull), exact classification of stable edges (foot of the
// perpendicular from the center of mass strictly inside the edge) and of
// maxima (vertex direction strictly inside the vertex's normal cone), then
// the angles in doubles (atan2 of exact differences rounded once). It can be
// cross-checked against a sampled radius function (sampled_minima_degrees).
//
// grid_fence_search is a breadth-first search over "resting sets": the set of
// stable orientations a part can rest on after each fence, together with the
// wall of that fence (which fixes the exit direction the next fence sees).
// Push directions come from a fine grid of step G degrees, strictly inside
// each wall's range and the fence-angle bounds. The state space is finite
// (subsets times walls), so the search is exhaustive: it returns the least
// number of fences that orients the part using grid angles only, or none.
// A grid transition is used only when every shifted orientation lies more
// than `boundary_epsilon_degrees` from a basin boundary, so every design the
// grid finds has positive tolerance and is a real design.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "partfeed/fence_design.h"
#include "partfeed/rational.h"

namespace partfeed::test {

// Angle reduced to [0, 360).
double normalized_degrees(double degrees);
// Smallest distance between two angles on the circle, in [0, 180].
double circular_distance_degrees(double a, double b);

class Numeric_push {
 public:
  // `outline`: any polygon with `center_of_mass` strictly inside its hull.
  Numeric_push(const std::vector<Rational_point>& outline, const Rational_point& center_of_mass,
               double symmetry_tolerance_degrees = 1e-4);

  std::size_t size() const { return stable_.size(); }
  // Stable orientations (contact normals), degrees in [0, 360), increasing
  // (0-based index i is the library's 1-based index i + 1).
  const std::vector<double>& stable_degrees() const { return stable_; }
  // Basin of stable orientation i: [basin_begin(i), basin_end(i)) (the
  // maxima before and after it; the end may be < begin when it wraps).
  const std::vector<double>& basin_begin_degrees() const { return begin_; }
  const std::vector<double>& basin_end_degrees() const { return end_; }
  int symmetry_order() const { return symmetry_order_; }

  // 0-based index of the stable orientation whose basin contains theta.
  std::size_t push_index(double theta_degrees) const;
  // Distance from theta to the nearest basin boundary (a maximum).
  double distance_to_boundary(double theta_degrees) const;

  // r(theta) = max over hull vertices of <v - C, u(theta)>.
  double radius(double theta_degrees) const;
  // Local minima of r sampled at `samples` equally spaced angles (degrees):
  // an independent check of stable_degrees (each within a sample step).
  std::vector<double> sampled_minima_degrees(std::size_t samples) const;

  // Orientations i and j are equivalent under the symmetry.
  bool equivalent(std::size_t i, std::size_t j) const;
  std::string describe() const;

 private:
  std::vector<double> hull_x_, hull_y_;  // hull vertices minus C
  std::vector<double> stable_, begin_, end_;
  std::vector<double> maxima_;            // sorted
  std::vector<std::size_t> basin_of_max_;  // stable index of the basin that maximum k begins
  int symmetry_order_ = 1;
};

enum class Oracle_mode { fences, push_plan };

struct Grid_oracle_options {
  Oracle_mode mode = Oracle_mode::fences;
  double grid_step_degrees = 0.1;
  // |f| in (lower, max) with lower = max(min_fence_angle, atan(friction)).
  double min_fence_angle_degrees = 0;
  double max_fence_angle_degrees = 90;
  double fence_friction = 0;
  double boundary_epsilon_degrees = 1e-7;
  std::size_t max_fences = 64;  // the search is exhaustive well before this
};

struct Grid_design {
  bool found = false;
  std::size_t fence_count = 0;
  std::vector<double> push_directions_degrees;  // psi_1 .. psi_m
  std::vector<Wall> walls;
  std::size_t states_visited = 0;
  bool exhausted = false;  // no design: every reachable state was expanded
};

// Least number of fences (or pushes) on the grid that leaves a single
// symmetry class of resting orientations.
Grid_design grid_fence_search(const Numeric_push& push, const Grid_oracle_options& options = Grid_oracle_options());

// The grid push directions of a wall that the options allow (fence mode).
std::vector<double> grid_push_directions(Wall wall, const Grid_oracle_options& options);

// Exit direction of a fence's tail: 0 (left wall), 180 (right wall).
double exit_degrees(Wall wall);
// The wall a push direction belongs to (psi in (270, 360): left; (180, 270):
// right; none otherwise).
Wall wall_of_push(double psi_degrees);

}  // namespace partfeed::test
