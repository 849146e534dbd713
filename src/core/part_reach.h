#pragma once
// How far a part reaches from its center of mass, for the code that works on
// it in doubles (safe widths, drawings): each has a range of sizes outside
// which its products of lengths overflow, underflow or leave what a viewer
// reads, and refuses a part outside it with this one message.

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "partfeed/errors.h"
#include "partfeed/part.h"

namespace partfeed::core {

// The largest coordinate, in absolute value, of a hull vertex relative to C
// (each difference exact before it is rounded): infinity beyond a double's
// range, 0 below it.
inline double reach_from_center_of_mass(const Part& part) {
  const Rational_point& c = part.center_of_mass();
  double reach = 0;
  for (const auto& v : part.hull())
    reach = std::max({reach, std::fabs(Rational(v.x - c.x).get_d()), std::fabs(Rational(v.y - c.y).get_d())});
  return reach;
}

// Throws Limit_exceeded unless least <= the part's reach <= most: "the part
// reaches R from its center of mass; <who> needs that reach between <least>
// and <most> (scale its coordinates)".
inline void require_reach(const Part& part, double least, double most, const std::string& who) {
  const double reach = reach_from_center_of_mass(part);
  if (reach >= least && reach <= most) return;
  std::ostringstream out;
  out << "the part reaches ";
  if (!std::isfinite(reach))
    out << "beyond the range of a double";
  else if (reach == 0)
    out << "less than the least double";
  else
    out << reach;
  out << " from its center of mass; " << who << " needs that reach between " << least << " and " << most
      << " (scale its coordinates)";
  throw Limit_exceeded(out.str());
}

}  // namespace partfeed::core
