#pragma once
// Cleaning and validation of a part's outline, before it becomes a Part.

#include <cstddef>
#include <vector>

#include "partfeed/rational.h"

namespace partfeed {

struct Cleaned_outline {
  std::vector<Rational_point> vertices;
  std::vector<std::size_t> input_indices;  // input index of each kept vertex
};

// Drops repeated consecutive vertices and vertices where the outline goes
// straight on. Throws Invalid_part for fewer than three distinct vertices,
// all vertices collinear, and spikes (the outline doubling back on itself).
Cleaned_outline clean_outline(const std::vector<Rational_point>& outline);

// Throws Invalid_part, naming two edges or a vertex and an edge, when the
// cleaned outline crosses or touches itself.
void check_simple(const Cleaned_outline& outline);

}  // namespace partfeed
