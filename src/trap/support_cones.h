#pragma once
// Support cones (seed 003, Fig. 5c): the intervals of chord directions beta
// over which both ends of the support segment S(beta) stay on the same two
// edges of the star hull. Numeric, built on the star hull's exact structure.

#include <cstddef>
#include <vector>

#include "trap/star_hull.h"

namespace partfeed::trap_detail {

// On the open interval (begin, end) of chord directions beta (radians, part
// frame), the support segment's end point in direction beta lies on `ahead`
// and its end point in direction beta + pi on `behind`.
struct Support_cone {
  double begin = 0;
  double end = 0;
  Radial_piece ahead;
  Radial_piece behind;
};

// Cones covering one full turn of beta, counter-clockwise from the first
// piece's begin. Each chord appears twice (beta and beta + pi, with ahead and
// behind swapped), so that for any orientation the chords whose `ahead` end
// points along +x are the cones meeting a half-turn window.
std::vector<Support_cone> support_cones(const Star_hull& hull);

}  // namespace partfeed::trap_detail
