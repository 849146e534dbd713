#pragma once
// Exact convex hull (Andrew's monotone chain with exact orientation predicates).

#include <cstddef>
#include <vector>

#include "partfeed/rational.h"
#include "partfeed/export.h"

namespace partfeed {

// The strictly convex hull of `points`, counter-clockwise, starting from the
// lowest point (leftmost among the lowest); collinear points are dropped.
// Fewer than three points in general position give the points' extreme ones
// (0, 1 or 2 points, in increasing x, then y). Coordinates as given, input
// frame; throws nothing but std::bad_alloc.
PARTFEED_API std::vector<Rational_point> convex_hull(const std::vector<Rational_point>& points);

// Where `point` lies with respect to `hull`, a strictly convex polygon in
// counter-clockwise order (as convex_hull returns it; other input gives
// meaningless answers). For on_boundary, `edge` is the index i of the hull
// edge from hull[i] to hull[(i + 1) % size]; at a vertex, either of its two
// edges. A hull of fewer than three points has no inside: always outside.
// Exact; throws nothing but std::bad_alloc.
struct Hull_location {
  enum class Kind { inside, on_boundary, outside } kind;
  std::size_t edge = 0;
};
PARTFEED_API Hull_location locate_in_convex(const std::vector<Rational_point>& hull, const Rational_point& point);

}  // namespace partfeed
