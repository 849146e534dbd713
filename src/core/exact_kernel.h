#pragma once
// The one place that names CGAL's exact kernel. Only src/ includes it, and
// few files do: each costs seconds and half a GiB to compile.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include "partfeed/direction.h"
#include "partfeed/rational.h"

namespace partfeed::exact {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = Kernel::FT;
using Point = Kernel::Point_2;
using Vector = Kernel::Vector_2;
using Segment = Kernel::Segment_2;
using Kernel_direction = Kernel::Direction_2;

// Integers below 2^53 enter the kernel as exact doubles: far cheaper than a
// rational, which the kernel must also convert to an interval.
inline FT to_ft(const Rational& q) {
  if (q.get_den() == 1 && mpz_sizeinbase(q.get_num_mpz_t(), 2) <= 53) return FT(q.get_d());
  return FT(q);
}
inline Point to_point(const Rational_point& p) { return Point(to_ft(p.x), to_ft(p.y)); }

Rational to_rational(const FT& value);
Rational_point to_rational_point(const Point& p);

// The CGAL direction held inside a partfeed::Direction.
const Kernel_direction& kernel_direction(const Direction& d);
Direction make_direction(const Kernel_direction& d);
Direction make_direction(const Vector& v);

}  // namespace partfeed::exact
