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
// and its end point in direction beta + pi on `behind`. Or, where begin ==
// end, the one chord at a direction where both ends jump (two vertices
// exactly opposite seen from C, each where the star hull steps out or in):
// the support segment there reaches the farther limit both ways, which the
// cones either side, each with one of them, do not hold.
struct Support_cone {
  // One end's edge (from Part::vertices()[edge] to the next vertex, or
  // no_edge) and the distance from C to its line.
  struct Side {
    std::size_t edge = no_edge;
    double distance = 0;
  };
  double begin = 0;
  double end = 0;
  Side ahead;
  Side behind;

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
// piece's begin, in order of begin (a one-chord cone before the cone that
// begins where it lies). Each chord appears twice (beta and beta + pi, with ahead and
// behind swapped), so that for any orientation the chords whose `ahead` end
// points along +x are the cones meeting a half-turn window.
std::vector<Support_cone> support_cones(const Star_hull& hull);

}  // namespace partfeed::trap_detail
