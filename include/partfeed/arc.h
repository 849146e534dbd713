#pragma once
// Arcs of the circle of directions, counter-clockwise from `begin` to `end`,
// with exact end points.

#include "partfeed/direction.h"
#include "partfeed/export.h"

namespace partfeed {

class PARTFEED_API Arc {
 public:
  // Which end points belong to the arc. Basins are half-open [begin, end).
  enum class Ends { open, closed_begin, closed };

  // The arc counter-clockwise from `begin` to `end`. When begin == end the arc
  // is the single point (Ends::closed) or the whole circle starting at
  // `begin` (Ends::closed_begin); an open arc with begin == end is the circle
  // minus that point. Any two directions make an arc: nothing is checked and
  // nothing but std::bad_alloc is thrown (as by every member here).
  Arc(Direction begin, Direction end, Ends ends = Ends::closed_begin);
  // The whole circle, as the closed_begin arc from `start` round to itself.
  static Arc full_circle(const Direction& start = Direction());

  const Direction& begin() const { return begin_; }
  const Direction& end() const { return end_; }
  Ends ends() const { return ends_; }
  // closed_begin with begin == end (the open arc with begin == end is not).
  bool is_full_circle() const;
  // closed with begin == end.
  bool is_point() const;

  // Exact: whether theta lies on the arc, its end points as `ends` says.
  bool contains(const Direction& theta) const;
  // Counter-clockwise extent in degrees, in [0, 360]: 360 for the whole circle
  // (with or without its point), 0 for a point. Numeric, from the end points'
  // degrees(): an arc narrower than their rounding (about 1e-13 degrees)
  // can read as 360.
  double width_degrees() const;

 private:
  Direction begin_;
  Direction end_;
  Ends ends_;
};

}  // namespace partfeed
