#include "fence/arc_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace partfeed::fence_detail {

namespace {

double ccw_degrees(const Direction& from, const Direction& to) { return (to - from).degrees(); }

}  // namespace

double Open_arc::width_degrees() const {
  if (is_full) return 360.0;
  const double width = ccw_degrees(low, high);
  return width == 0.0 ? 360.0 : width;
}

bool Open_arc::contains(const Direction& d) const {
  if (is_full) return true;
  return Direction::is_strictly_between(low, d, high);
}

Open_arc widest_common_arc(const Open_arc& a, const Open_arc& b) {
  if (a.is_full) return b;
  if (b.is_full) return a;
  // A piece of the intersection starts where one arc starts inside the other,
  // and ends at whichever end comes first after that start.
  std::vector<Open_arc> pieces;
  auto piece_from = [&](const Direction& start) {
    const Direction& end = Direction::is_strictly_between(start, a.high, b.high) || a.high == b.high ? a.high : b.high;
    pieces.push_back({start, end});
  };
  if (a.low == b.low) {
    piece_from(a.low);
  } else {
    if (a.contains(b.low)) piece_from(b.low);
    if (b.contains(a.low)) piece_from(a.low);
  }
  if (pieces.empty()) throw std::logic_error("widest_common_arc: the arcs do not intersect");
  return *std::max_element(pieces.begin(), pieces.end(),
                           [](const Open_arc& x, const Open_arc& y) { return x.width_degrees() < y.width_degrees(); });
}

Direction middle_of(const Open_arc& arc) {
  if (arc.is_full) return arc.low.opposite();
  const double width = arc.width_degrees();
  const Direction guess = arc.low + Direction::from_degrees(width / 2);
  if (arc.contains(guess)) return guess;
  // Too narrow for the rounded guess: any positive combination of the two end
  // vectors lies strictly inside an arc narrower than 180 degrees.
  if (width >= 180.0) throw std::logic_error("middle_of: a wide arc whose middle was not inside it");
  // Each end scaled exactly to a largest coordinate of 1 first: the exact
  // coordinates of a direction built by turning can exceed a double's range.
  auto scaled = [](const Direction& d) {
    const Rational x = d.x(), y = d.y();
    const Rational largest = abs(x) > abs(y) ? Rational(abs(x)) : Rational(abs(y));
    return std::array<Rational, 2>{x / largest, y / largest};
  };
  const auto low = scaled(arc.low), high = scaled(arc.high);
  const Rational wl(std::hypot(high[0].get_d(), high[1].get_d()));  // equalise the lengths (both in [1, sqrt 2])
  const Rational wh(std::hypot(low[0].get_d(), low[1].get_d()));
  return Direction(low[0] * wl + high[0] * wh, low[1] * wl + high[1] * wh);
}

double distance_to_nearer_end(const Open_arc& arc, const Direction& d) {
  if (arc.is_full) return 180.0;
  return std::min(ccw_degrees(arc.low, d), ccw_degrees(d, arc.high));
}

}  // namespace partfeed::fence_detail
