#pragma once
// A part: a simple polygon and its center of mass, exact.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "partfeed/rational.h"
#include "partfeed/export.h"

namespace partfeed {

// Limits checked before any heavy work (see docs/FORMATS.md): by Part's
// constructor and by the part readers.
struct Part_limits {
  std::size_t max_vertices = 1'000'000;
  std::size_t max_coordinate_bits = 4096;  // numerator plus denominator bits
};

class PARTFEED_API Part {
 public:
  // Builds a part from its outline, in either orientation, and its center of
  // mass (default: the exact area centroid). Repeated consecutive vertices and
  // vertices where the outline goes straight on are removed. Throws
  // Invalid_part, naming 0-based input vertex indices, for: fewer than three
  // distinct vertices, zero area, an outline that crosses or touches itself
  // (including a spike that doubles back), and a center of mass not strictly
  // inside the convex hull. Throws Limit_exceeded, before any geometry is
  // checked, for more than limits.max_vertices vertices or a coordinate (of a
  // vertex or the center of mass) of more than limits.max_coordinate_bits.
  explicit Part(std::vector<Rational_point> outline, std::optional<Rational_point> center_of_mass = std::nullopt,
                std::string name = "", const Part_limits& limits = Part_limits());

  const std::string& name() const { return name_; }
  // The cleaned outline, counter-clockwise.
  const std::vector<Rational_point>& vertices() const { return vertices_; }
  // 0-based input index of each cleaned vertex (a clockwise input's indices
  // come out in reverse order).
  const std::vector<std::size_t>& input_indices() const { return input_indices_; }
  // Input coordinates: the given center of mass, else area_centroid().
  const Rational_point& center_of_mass() const { return center_of_mass_; }
  bool center_of_mass_given() const { return center_of_mass_given_; }
  // Exact area (positive) and area centroid of the outline, input units and
  // coordinates.
  const Rational& area() const { return area_; }
  const Rational_point& area_centroid() const { return area_centroid_; }
  // Strictly convex hull of the outline, counter-clockwise from its lowest
  // point (leftmost among the lowest), input coordinates.
  const std::vector<Rational_point>& hull() const { return hull_; }
  bool input_was_clockwise() const { return input_was_clockwise_; }
  std::size_t removed_vertex_count() const { return removed_vertex_count_; }
  // Largest distance between two vertices, in input units, computed in
  // doubles over the hull (at any scale: infinite only where the diameter
  // itself exceeds a double's range): for drawing scales, defaults and
  // size-relative tolerances, not exact decisions.
  double diameter() const;

 private:
  std::string name_;
  std::vector<Rational_point> vertices_;
  std::vector<std::size_t> input_indices_;
  Rational_point center_of_mass_;
  bool center_of_mass_given_ = false;
  Rational area_;
  Rational_point area_centroid_;
  std::vector<Rational_point> hull_;
  bool input_was_clockwise_ = false;
  std::size_t removed_vertex_count_ = 0;
};

}  // namespace partfeed
