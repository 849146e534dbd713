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

  // Precomputed for evaluation without trigonometry: an orientation only
  // rotates these unit vectors.
  struct Unit {
    double x = 1, y = 0;
  };
  Unit begin_direction, end_direction;   // u(begin), u(end)
  Unit ahead_normal, behind_normal;      // the two edges' lines' unit normals
  double ahead_at_begin = 0, ahead_at_end = 0;    // distance from C to the star hull at begin, end
  double behind_at_begin = 0, behind_at_end = 0;  // the same at begin + pi, end + pi
  // The largest of those four: no end of the cone's chords lies farther
  // from C (the distance along an edge's line is convex in the angle).
  double farthest = 0;
};

// Cones covering one full turn of beta, counter-clockwise from the first
// piece's begin. Each chord appears twice (beta and beta + pi, with ahead and
// behind swapped), so that for any orientation the chords whose `ahead` end
// points along +x are the cones meeting a half-turn window.
std::vector<Support_cone> support_cones(const Star_hull& hull);

}  // namespace partfeed::trap_detail
