#pragma once
// Cleaning and validation of a part's outline, before it becomes a Part. The
// outline is converted to CGAL's kernel once, scaled by the common
// denominator of its coordinates so that the kernel's fast interval filter
// settles ties between decimal coordinates (every predicate used here is
// invariant under a positive scale).

#include <cstddef>
#include <vector>

#include "partfeed/rational.h"

namespace partfeed {

struct Checked_outline {
  std::vector<std::size_t> vertices;  // input indices of the kept vertices, counter-clockwise
  std::vector<std::size_t> hull;      // input indices of the strictly convex hull, counter-clockwise from the lowest
  bool input_was_clockwise = false;
  Rational scale = 1;                 // kernel coordinates = scale * input coordinates
};

// Drops repeated consecutive vertices and vertices where the outline goes
// straight on, then checks that it is simple. Throws Invalid_part, naming
// input vertex indices, for fewer than three distinct vertices, all vertices
// collinear, spikes (the outline doubling back), and outlines that cross or
// touch themselves.
Checked_outline check_outline(const std::vector<Rational_point>& outline);

// Throws Invalid_part unless `center_of_mass` lies strictly inside the hull.
void check_center_of_mass(const std::vector<Rational_point>& outline, const Checked_outline& checked,
                          const Rational_point& center_of_mass, bool given);

}  // namespace partfeed
