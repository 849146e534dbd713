#pragma once
// Lookup in consecutive angular intervals that cover one full turn from the
// first one's begin: the star hull's radial pieces and the support cones.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace partfeed::trap_detail {

// The index of the interval whose [begin, next begin) contains theta
// (radians, within a few turns of the intervals' range); `Interval` has a
// `begin` in radians, ascending over the vector.
template <class Interval>
std::size_t interval_at(const std::vector<Interval>& intervals, double theta) {
  constexpr double two_pi = 2 * 3.14159265358979323846264338327950;
  const double origin = intervals.front().begin;
  double t = std::fmod(theta - origin, two_pi);
  if (t < 0) t += two_pi;
  t += origin;
  const auto it = std::upper_bound(intervals.begin(), intervals.end(), t,
                                   [](double value, const Interval& i) { return value < i.begin; });
  return it == intervals.begin() ? intervals.size() - 1 : static_cast<std::size_t>(it - intervals.begin() - 1);
}

}  // namespace partfeed::trap_detail
