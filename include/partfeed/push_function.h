#pragma once
// The radius and push functions of a part (MODEL.md section 2): stable and
// unstable orientations, basins, F on directions and arcs, symmetry,
// probabilities. All orientations are contact normals in the part frame
// (input coordinates translated so that the center of mass is the origin).

#include <cstddef>
#include <vector>

#include "partfeed/arc.h"
#include "partfeed/direction.h"
#include "partfeed/part.h"
#include "partfeed/rational.h"
#include "partfeed/export.h"

namespace partfeed {

struct Stable_orientation {
  int index = 0;               // 1-based, by increasing angle of the contact normal in [0, 360)
  Direction contact_normal;    // outward normal of the hull edge the part rests on
  Rational_point edge_begin;   // that hull edge, counter-clockwise, input coordinates
  Rational_point edge_end;
  Arc basin;                   // [unstable maximum before, unstable maximum after); the whole circle for a single one
  double probability = 0;      // basin width / 360 degrees
  double radius = 0;           // distance from the center of mass to the edge's line, input units
  double margin_ccw_degrees = 0;  // basin end minus contact normal, degrees
  double margin_cw_degrees = 0;   // contact normal minus basin begin, degrees

  Stable_orientation() : basin(Arc::full_circle()) {}
};

// Symmetry tolerance: orientations whose push-function structure agrees to
// within this many degrees cannot be told apart by any fence (whose
// tolerances are degrees). Exact rational outlines cannot have 3- or 6-fold
// symmetry, so CAD outlines of regular polygons are symmetric only to within
// rounding: 6 decimals on a part of radius 1/2 already move directions by
// about 7e-4 degrees.
constexpr double default_symmetry_tolerance_degrees = 0.01;

class PARTFEED_API Push_function {
 public:
  // Copies what it needs from `part` (which may then go). Throws
  // Invalid_option unless 0 <= symmetry_tolerance_degrees < 1 (NaN
  // included); std::logic_error only on an internal inconsistency.
  explicit Push_function(const Part& part, double symmetry_tolerance_degrees = default_symmetry_tolerance_degrees);

  // Part::center_of_mass(), input coordinates.
  const Rational_point& center_of_mass() const { return center_of_mass_; }
  // Strictly convex hull, counter-clockwise, input coordinates.
  const std::vector<Rational_point>& hull() const { return hull_; }
  // Never empty; element i has index i + 1.
  const std::vector<Stable_orientation>& stable_orientations() const { return stable_; }
  std::size_t size() const { return stable_.size(); }
  // Unstable orientations (local maxima of the radius function): the direction
  // from the center of mass to a hull vertex; maximum(i) begins basin i.
  // Precondition: i < size() (unchecked).
  const Direction& maximum(std::size_t i) const { return stable_[i].basin.begin(); }

  // 0-based index of the stable orientation whose basin contains theta (a
  // contact normal, part frame); a maximum belongs to the basin it begins.
  // Exact; these queries throw nothing but std::bad_alloc.
  std::size_t basin_index(const Direction& theta) const;
  // F(theta): the contact normal of the stable orientation reached.
  const Direction& operator()(const Direction& theta) const { return stable_[basin_index(theta)].contact_normal; }
  // F on an arc: the closed arc from F of its first point to F of its last
  // point (the whole circle's image spans all stable orientations).
  Arc image(const Arc& arc) const;
  // 0-based indices of the stable orientations the arc's points reach, in
  // counter-clockwise order starting with F(arc.begin()).
  std::vector<std::size_t> image_indices(const Arc& arc) const;

  // Largest k with F(theta + 360/k) = F(theta) + 360/k, to within the symmetry
  // tolerance; exact when symmetry_is_exact().
  int symmetry_order() const { return symmetry_order_; }
  bool symmetry_is_exact() const { return symmetry_is_exact_; }
  double symmetry_tolerance_degrees() const { return symmetry_tolerance_degrees_; }

  // r(theta) in input units, theta in radians (part frame), in doubles, for
  // plots and brute-force checks.
  double radius(double theta_radians) const;

 private:
  void find_symmetry(double tolerance_degrees);

  Rational_point center_of_mass_;
  std::vector<Rational_point> hull_;
  std::vector<Stable_orientation> stable_;
  int symmetry_order_ = 1;
  bool symmetry_is_exact_ = true;
  double symmetry_tolerance_degrees_ = default_symmetry_tolerance_degrees;
};

}  // namespace partfeed
