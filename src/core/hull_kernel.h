#pragma once
// Hull algorithms on kernel points, shared by the public convex_hull and by
// Part's validation (which converts its outline to the kernel once).

#include <cstddef>
#include <vector>

#include "core/exact_kernel.h"
#include "partfeed/convex_hull.h"

namespace partfeed::exact {

// Indices into `points` of the strictly convex hull, counter-clockwise,
// starting from the lowest point (leftmost among the lowest).
std::vector<std::size_t> hull_indices(const std::vector<Point>& points);

// Where `p` lies with respect to the strictly convex counter-clockwise `hull`.
Hull_location locate_in_convex(const std::vector<Point>& hull, const Point& p);

}  // namespace partfeed::exact
