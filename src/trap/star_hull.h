#pragma once
// The star hull of a part about its center of mass C (seed 003, Fig. 5b):
// the union of the support segments, i.e. for every direction theta from C
// the farthest boundary point of the part along the ray. Which edge is
// farthest on each angular interval is decided exactly; the intervals' end
// angles and the edges' lines are then kept as doubles for evaluation.

#include <cstddef>
#include <vector>

#include "partfeed/part.h"

namespace partfeed::trap_detail {

// No edge: the ray from C meets the part nowhere (C outside the part, in a
// notch), so that end of a support segment is C itself.
constexpr std::size_t no_edge = static_cast<std::size_t>(-1);

// On the open angular interval (begin, end), the farthest boundary point in
// direction theta lies on `edge` (from Part::vertices()[edge] to the next
// vertex), at distance distance / cos(theta - normal) from C.
struct Radial_piece {
  double begin = 0;  // radians, part frame; end > begin, end - begin < pi
  double end = 0;
  std::size_t edge = no_edge;
  double normal = 0;    // outward normal angle of the edge's line, radians
  double distance = 0;  // distance from C to the edge's line (> 0)
};

struct Star_hull {
  // Consecutive pieces, counter-clockwise, covering one full turn from
  // pieces.front().begin; neighbours with the same edge are merged.
  std::vector<Radial_piece> pieces;
};

Star_hull build_star_hull(const Part& part);

// Distance from C to the star hull's boundary in direction theta on `piece`.
double radial_distance(const Radial_piece& piece, double theta);

}  // namespace partfeed::trap_detail
