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

// No piece (see Radial_piece::Opposite).
constexpr std::size_t no_piece = static_cast<std::size_t>(-1);

struct Plane_vector {
  double x = 0, y = 0;
};

// On the open angular interval (begin, end), the farthest boundary point in
// direction theta lies on `edge` (from Part::vertices()[edge] to the next
// vertex), at distance distance / (u(theta) . normal) from C.
struct Radial_piece {
  double begin = 0;  // radians, part frame; end > begin, end - begin < pi
  double end = 0;
  std::size_t edge = no_edge;
  Plane_vector normal;  // the unit outward normal of the edge's line
  double distance = 0;  // distance from C to the edge's line (> 0)
  // The support cones' end chords end at these distances, so they are not
  // taken from the angles: where a ray meets an edge almost edge-on (as rays
  // from C do on long thin parts) distance / cos(theta - normal angle) is
  // badly conditioned, and came out 1e-8 of the size too long at 10^7:1.
  Plane_vector begin_direction;    // from C along begin: the vertex there (doubles)
  double at_begin = 0, at_end = 0;  // the distance from C along begin and end (where a vertex lies there, its own)
  // The piece whose begin lies nearest half a turn from this one's begin,
  // where that is within rounding (else no_piece), and on which side of that
  // begin the half turn lies, decided exactly. The support cones' breaks
  // must keep that order, which rounded angles need not:
  // - two vertex vectors exactly opposite but of different lengths can round
  //   to angles an ulp apart: the breaks must be one, or the chord with both
  //   ends' farther limits is lost (gears came out 0.18 of their size narrow);
  // - where C lies within rounding of an edge's line, its two vertices are
  //   all but opposite, and the sliver of a cone between them must lie on
  //   the right side (its chords run along the edge, from end to end).
  // Where the half turn is not exactly that begin, the piece it lies in and
  // the distance from C along it to that piece's edge: exact, then rounded,
  // where the ray meets the edge almost edge-on (the two vertices all but
  // opposite from C, on a needle), as the crossing in doubles is then badly
  // conditioned (it was 2e-7 too far on a needle 4e9 long, beyond the
  // part's own front); else in doubles.
  struct Opposite {
    std::size_t piece = no_piece;
    int side = 0;  // -1 clockwise of its begin, 0 on it, +1 counter-clockwise
    std::size_t holding = no_piece;
    double distance = 0;
  } opposite;
};

struct Star_hull {
  // Consecutive pieces, counter-clockwise, covering one full turn from
  // pieces.front().begin; neighbours with the same edge are merged.
  std::vector<Radial_piece> pieces;
};

Star_hull build_star_hull(const Part& part);

// Distance from C to the star hull's boundary on `piece` along `direction`
// (any length): distance / (u . normal), u the unit vector along it. (Not
// from an angle: rounding turns a vector by no more than a few units in the
// last place of its own coordinates.) Not finite, or negative, where the
// direction misses the edge's line.
double radial_distance(const Radial_piece& piece, const Plane_vector& direction);

}  // namespace partfeed::trap_detail
