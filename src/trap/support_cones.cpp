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
  // The cones' ends: the pieces' begins and their opposites, each with a
  // vector along it and which piece begins there or half a turn away.
  struct Break {
    double angle;
    Plane_vector direction;
    std::size_t begins = no_edge, opposite_begins = no_edge;
  };
  std::vector<Break> breaks;
  breaks.reserve(2 * pieces.size() + 1);
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const Radial_piece& p = pieces[k];
    breaks.push_back({p.begin, p.begin_direction, k, no_edge});
    double opposite = std::fmod(p.begin + pi - origin, two_pi);
    if (opposite < 0) opposite += two_pi;
    breaks.push_back({origin + opposite, {-p.begin_direction.x, -p.begin_direction.y}, no_edge, k});
  }
  std::sort(breaks.begin(), breaks.end(), [](const Break& a, const Break& b) { return a.angle < b.angle; });
  // (One break per angle, with what begins there either way.)
  std::vector<Break> merged;
  for (const Break& b : breaks) {
    if (merged.empty() || merged.back().angle != b.angle) {
      merged.push_back(b);
      continue;
    }
    Break& m = merged.back();
    if (b.begins != no_edge) {
      m.begins = b.begins;
      m.direction = b.direction;
    }
    if (b.opposite_begins != no_edge) m.opposite_begins = b.opposite_begins;
  }
  merged.push_back(merged.front());
  merged.back().angle += two_pi;

  const std::size_t count = pieces.size();
  std::vector<Support_cone> cones;
  cones.reserve(merged.size());
  for (std::size_t k = 0; k + 1 < merged.size(); ++k) {
    const Break& first = merged[k];
    const Break& last = merged[k + 1];
    if (!(last.angle > first.angle)) continue;
    const double middle = 0.5 * (first.angle + last.angle);
    const std::size_t ahead = interval_at(pieces, middle), behind = interval_at(pieces, middle + pi);
    Support_cone cone;
    cone.begin = first.angle;
    cone.end = last.angle;
    cone.ahead = pieces[ahead];
    cone.behind = pieces[behind];
    cone.begin_direction = {std::cos(cone.begin), std::sin(cone.begin)};
    cone.end_direction = {std::cos(cone.end), std::sin(cone.end)};
    cone.ahead_normal = {cone.ahead.normal.x, cone.ahead.normal.y};
    cone.behind_normal = {cone.behind.normal.x, cone.behind.normal.y};
    // Where a piece ends at the cone's end, its own distance there (a
    // vertex's, where one lies there); else the distance along the break.
    const auto opposite = [](const Plane_vector& u) { return Plane_vector{-u.x, -u.y}; };
    cone.ahead_at_begin =
        first.begins == ahead ? cone.ahead.at_begin : radial_distance(cone.ahead, first.direction);
    cone.ahead_at_end =
        last.begins == (ahead + 1) % count ? cone.ahead.at_end : radial_distance(cone.ahead, last.direction);
    cone.behind_at_begin = first.opposite_begins == behind ? cone.behind.at_begin
                                                           : radial_distance(cone.behind, opposite(first.direction));
    cone.behind_at_end = last.opposite_begins == (behind + 1) % count
                             ? cone.behind.at_end
                             : radial_distance(cone.behind, opposite(last.direction));
    cone.farthest = std::max({cone.ahead_at_begin, cone.ahead_at_end, cone.behind_at_begin, cone.behind_at_end});
    cones.push_back(cone);
  }
  return cones;
}

}  // namespace partfeed::trap_detail
