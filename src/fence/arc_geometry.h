#pragma once
// Open arcs of exact directions: intersection, middle, distances. Used to
// turn the search's path of states into fence angles.

#include "partfeed/direction.h"

namespace partfeed::fence_detail {

// The open arc counter-clockwise from `low` to `high` (or the whole circle).
struct Open_arc {
  Direction low;
  Direction high;
  bool is_full = false;

  static Open_arc full_circle(const Direction& start) { return {start, start, true}; }
  double width_degrees() const;
  bool contains(const Direction& d) const;
};

// The widest connected piece of the intersection of two open arcs, which
// must intersect; `b` is narrower than 180 degrees.
Open_arc widest_common_arc(const Open_arc& a, const Open_arc& b);

// An exact direction strictly inside `arc`, at its middle to within rounding.
Direction middle_of(const Open_arc& arc);

// Degrees from `d` (inside `arc`) to the nearer end of `arc`.
double distance_to_nearer_end(const Open_arc& arc, const Direction& d);

}  // namespace partfeed::fence_detail
