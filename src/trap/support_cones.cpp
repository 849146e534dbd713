#include "trap/support_cones.h"

#include <algorithm>
#include <cmath>

#include "trap/angular_intervals.h"

namespace partfeed::trap_detail {

namespace {

constexpr double pi = 3.14159265358979323846264338327950;
constexpr double two_pi = 2 * pi;

}  // namespace

std::vector<Support_cone> support_cones(const Star_hull& hull) {
  const auto& pieces = hull.pieces;
  const double origin = pieces.front().begin;
  std::vector<double> breaks;
  breaks.reserve(2 * pieces.size() + 1);
  for (const auto& p : pieces) {
    breaks.push_back(p.begin);
    double opposite = std::fmod(p.begin + pi - origin, two_pi);
    if (opposite < 0) opposite += two_pi;
    breaks.push_back(origin + opposite);
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  breaks.push_back(origin + two_pi);

  std::vector<Support_cone> cones;
  cones.reserve(breaks.size());
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    if (!(breaks[k + 1] > breaks[k])) continue;
    const double middle = 0.5 * (breaks[k] + breaks[k + 1]);
    Support_cone cone;
    cone.begin = breaks[k];
    cone.end = breaks[k + 1];
    cone.ahead = pieces[interval_at(pieces, middle)];
    cone.behind = pieces[interval_at(pieces, middle + pi)];
    cone.begin_direction = {std::cos(cone.begin), std::sin(cone.begin)};
    cone.end_direction = {std::cos(cone.end), std::sin(cone.end)};
    cone.ahead_normal = {std::cos(cone.ahead.normal), std::sin(cone.ahead.normal)};
    cone.behind_normal = {std::cos(cone.behind.normal), std::sin(cone.behind.normal)};
    cone.ahead_at_begin = radial_distance(cone.ahead, cone.begin);
    cone.ahead_at_end = radial_distance(cone.ahead, cone.end);
    cone.behind_at_begin = radial_distance(cone.behind, cone.begin + pi);
    cone.behind_at_end = radial_distance(cone.behind, cone.end + pi);
    cone.farthest = std::max({cone.ahead_at_begin, cone.ahead_at_end, cone.behind_at_begin, cone.behind_at_end});
    cones.push_back(cone);
  }
  return cones;
}

}  // namespace partfeed::trap_detail
