#pragma once
// Points of a part in its frame as the trap module evaluates it (MODEL.md
// section 4): relative to the center of mass C, in doubles. Each difference
// is taken exactly before it is rounded, so a part far from the origin
// keeps its shape.

#include <array>
#include <vector>

#include "partfeed/part.h"

namespace partfeed::trap_detail {

inline std::vector<std::array<double, 2>> about_center_of_mass(const Part& part, const std::vector<Rational_point>& points) {
  const Rational_point& c = part.center_of_mass();
  std::vector<std::array<double, 2>> out;
  out.reserve(points.size());
  for (const auto& v : points) out.push_back({Rational(v.x - c.x).get_d(), Rational(v.y - c.y).get_d()});
  return out;
}

}  // namespace partfeed::trap_detail
