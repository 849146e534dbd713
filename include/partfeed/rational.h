#pragma once
// Exact numbers of the public API. Coordinates are GMP rationals so that a
// decimal such as 0.1 is exactly 1/10; CGAL types never appear in public headers.
// Every Rational passed in must be canonical, as GMP requires: mpq_class(p, q)
// is not reduced until canonicalize() is called (Part reduces its own input,
// Direction and convex_hull do not).

#include <gmpxx.h>

namespace partfeed {

using Rational = mpq_class;

struct Rational_point {
  Rational x;
  Rational y;
};

inline bool operator==(const Rational_point& a, const Rational_point& b) { return a.x == b.x && a.y == b.y; }
inline bool operator!=(const Rational_point& a, const Rational_point& b) { return !(a == b); }

}  // namespace partfeed
