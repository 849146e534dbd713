#pragma once
// The outline of a comb for the trap tests: a base from x = 0 to the last
// tooth's right end, `base` high, with teeth standing on it. Not star-shaped
// about an inner point in general, and its centroid may lie in a notch.

#include <array>
#include <cstddef>
#include <vector>

namespace partfeed::test {

// teeth: (x0, x1, top) of each tooth, left to right, x0 of the first at 0,
// top above `base`. Counter-clockwise from the origin.
template <class Number>
std::vector<std::array<Number, 2>> comb_outline(const std::vector<std::array<Number, 3>>& teeth, Number base) {
  std::vector<std::array<Number, 2>> points{{0, 0}, {teeth.back()[1], 0}};
  for (std::size_t i = teeth.size(); i-- > 0;) {
    const auto& [x0, x1, top] = teeth[i];
    points.push_back({x1, top});
    points.push_back({x0, top});
    if (i > 0) {
      points.push_back({x0, base});
      points.push_back({teeth[i - 1][1], base});
    }
  }
  return points;
}

}  // namespace partfeed::test
