#include "fence/belt_model.h"

#include <algorithm>
#include <cmath>

namespace partfeed::fence_detail {

Fence_angle_bounds fence_angle_bounds(const Fence_options& options) {
  const double friction_bound = std::atan(options.fence_friction) * 180.0 / M_PI;
  return {std::max(options.min_fence_angle_degrees, friction_bound), options.max_fence_angle_degrees};
}

Belt_model Belt_model::from_options(const Fence_options& options) {
  Belt_model belt;
  if (options.unconstrained) {
    belt.push_plan = true;
    belt.walls.push_back(Wall_model{});
    return belt;
  }
  const Fence_angle_bounds f = fence_angle_bounds(options);
  const Rational lag(options.tail_lag_degrees);
  Wall_model left;
  left.wall = Wall::left;
  left.psi_low = Direction::from_degrees(Rational(270) + Rational(f.low));
  left.psi_high = Direction::from_degrees(Rational(270) + Rational(f.high));
  left.exit = Direction::from_degrees(Rational(360) - lag);
  left.tail_turns_ccw = true;
  Wall_model right;
  right.wall = Wall::right;
  right.psi_low = Direction::from_degrees(Rational(270) - Rational(f.high));
  right.psi_high = Direction::from_degrees(Rational(270) - Rational(f.low));
  right.exit = Direction::from_degrees(Rational(180) + lag);
  right.tail_turns_ccw = false;
  belt.walls = {left, right};
  return belt;
}

}  // namespace partfeed::fence_detail
