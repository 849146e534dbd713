// The independent check of a fence design. It shares no code with the
// search: it reads the model of MODEL.md section 3 directly, and proves the
// design with finite sets. After the first fence a part rests on one of
// finitely many stable edges. As a later fence ranges over its admissible
// interval, a part resting on edge j arrives anywhere in an open arc; the
// edges it can rest on next are those of every basin that arc meets. The
// sets so propagated hold every edge a part can rest on for every setting
// of every fence inside its interval.

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>

#include "partfeed/fence_design.h"

namespace partfeed {

namespace {

std::string degrees_text(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

struct Wall_limits {
  Direction low, high;  // the open range of push directions
  Direction exit;
};

Wall_limits limits_of(Wall wall, const Fence_options& options) {
  const double friction = std::atan(options.fence_friction) * 180.0 / M_PI;
  const Rational f_low(std::max(options.min_fence_angle_degrees, friction));
  const Rational f_high(options.max_fence_angle_degrees);
  const Rational lag(options.tail_lag_degrees);
  if (wall == Wall::left)
    return {Direction::from_degrees(270 + f_low), Direction::from_degrees(270 + f_high), Direction::from_degrees(360 - lag)};
  return {Direction::from_degrees(270 - f_high), Direction::from_degrees(270 - f_low), Direction::from_degrees(180 + lag)};
}

// Is the interval (low, high) a sub-arc of the closed range [range_low, range_high]?
bool inside_range(const Direction& low, const Direction& high, const Direction& range_low, const Direction& range_high) {
  auto in_closed = [&](const Direction& d) {
    return d == range_low || d == range_high || Direction::is_strictly_between(range_low, d, range_high);
  };
  return in_closed(low) && in_closed(high) && !Direction::is_strictly_between(low, range_high, high);
}

// The basins that the open arc (from, to) meets, from an arc narrower than
// the whole circle.
std::vector<std::size_t> basins_met(const Push_function& push, const Direction& from, const Direction& to) {
  const std::size_t n = push.size();
  std::size_t b = push.basin_index(from);  // also right when `from` is a maximum: the arc starts just after it
  std::vector<std::size_t> met{b};
  for (std::size_t step = 1; step < n; ++step) {
    const Direction& next_maximum = push.maximum((b + 1) % n);
    if (!Direction::is_strictly_between(from, next_maximum, to)) break;
    b = (b + 1) % n;
    met.push_back(b);
  }
  return met;
}

}  // namespace

std::vector<Fence> fences_at(const std::vector<Direction>& push_directions, bool push_plan) {
  std::vector<Fence> fences;
  for (std::size_t i = 0; i < push_directions.size(); ++i) {
    Fence fence;
    fence.index = static_cast<int>(i + 1);
    fence.push_direction = push_directions[i];
    fence.push_direction_degrees = fence.push_direction.degrees();
    fence.wall = push_plan ? Wall::none : fence.push_direction_degrees > 270.0 ? Wall::left : Wall::right;
    fence.fence_angle_degrees = push_plan ? fence.push_direction_degrees : fence.push_direction_degrees - 270.0;
    fence.admissible_low = fence.admissible_high = fence.push_direction;
    fence.admissible_low_degrees = fence.admissible_high_degrees = fence.push_direction_degrees;
    fences.push_back(std::move(fence));
  }
  return fences;
}

Fence_verification verify_fence_design(const Push_function& push, const std::vector<Fence>& fences,
                                       const Fence_options& options) {
  // The limits below are compared in exact arithmetic: a NaN must not reach it.
  options.validate();
  Fence_verification result;
  const std::size_t n = push.size();
  auto fail = [&](const std::string& message) {
    result.passed = false;
    result.message = message;
    return result;
  };
  if (fences.empty()) return fail("the design has no fences");

  const double required = std::max(options.tail_lag_degrees, options.min_tolerance_degrees);
  // Each wall's limits, made once (exact directions from decimal degrees).
  std::optional<Wall_limits> left_limits, right_limits;
  auto limits_for = [&](Wall wall) -> const Wall_limits& {
    std::optional<Wall_limits>& limits = wall == Wall::left ? left_limits : right_limits;
    if (!limits) limits = limits_of(wall, options);
    return *limits;
  };
  // Walls and ranges.
  for (const Fence& fence : fences) {
    const std::string name = "fence " + std::to_string(fence.index);
    // An interval whose ends coincide at psi is a fence set exactly; one whose
    // ends coincide elsewhere is the circle minus that point.
    const bool exact_setting = fence.admissible_low == fence.admissible_high && fence.push_direction == fence.admissible_low;
    if (!exact_setting && !Direction::is_strictly_between(fence.admissible_low, fence.push_direction, fence.admissible_high))
      return fail(name + ": its push direction lies outside its own admissible interval");
    if (options.unconstrained) continue;
    const Direction down(0, -1);
    const bool left = Direction::is_strictly_between(down, fence.push_direction, Direction(1, 0));
    const bool right = Direction::is_strictly_between(Direction(-1, 0), fence.push_direction, down);
    if (!left && !right)
      return fail(name + ": push direction " + degrees_text(fence.push_direction.degrees()) +
                  " degrees does not push against the belt's motion from a wall (it must lie in (180, 270) or (270, 360))");
    const Wall wall = left ? Wall::left : Wall::right;
    if (wall != fence.wall)
      return fail(name + ": push direction " + degrees_text(fence.push_direction.degrees()) + " degrees belongs to the " +
                  wall_name(wall) + " wall, not the " + wall_name(fence.wall) + " wall");
    const Wall_limits& limits = limits_for(wall);
    const bool within = exact_setting ? Direction::is_strictly_between(limits.low, fence.push_direction, limits.high)
                                      : inside_range(fence.admissible_low, fence.admissible_high, limits.low, limits.high);
    if (!within)
      return fail(name + ": its push direction or admissible interval leaves the fence-angle limits of the " +
                  wall_name(wall) + " wall");
  }

  // Propagation of the whole circle of initial orientations.
  std::set<std::size_t> resting;
  for (std::size_t j = 0; j < n; ++j) resting.insert(j);
  auto as_indices = [](const std::set<std::size_t>& s) {
    std::vector<int> v;
    for (std::size_t j : s) v.push_back(static_cast<int>(j + 1));
    return v;
  };
  result.resting.push_back(as_indices(resting));
  for (std::size_t i = 1; i < fences.size(); ++i) {
    const Fence& fence = fences[i];
    const Fence& previous = fences[i - 1];
    const Direction exit = options.unconstrained ? previous.push_direction : limits_for(previous.wall).exit;
    std::set<std::size_t> next;
    for (std::size_t j : resting) {
      const Direction& s = push.stable_orientations()[j].contact_normal;
      if (fence.admissible_low == fence.admissible_high && fence.push_direction == fence.admissible_low) {
        // A fence set exactly: the part arrives at one direction, which must
        // not be an unstable equilibrium.
        const Direction arrival = s + fence.push_direction - exit;
        const std::size_t b = push.basin_index(arrival);
        if (push.size() > 1 && arrival == push.maximum(b))
          return fail("fence " + std::to_string(fence.index) + ": a part resting on orientation " + std::to_string(j + 1) +
                      " arrives exactly on an unstable orientation");
        next.insert(b);
        continue;
      }
      for (std::size_t b : basins_met(push, s + fence.admissible_low - exit, s + fence.admissible_high - exit))
        next.insert(b);
    }
    resting = std::move(next);
    result.resting.push_back(as_indices(resting));
  }

  // One orientation up to symmetry.
  const std::size_t period = n / static_cast<std::size_t>(push.symmetry_order());
  const std::size_t first = *resting.begin();
  for (std::size_t j : resting)
    if ((j + n - first) % period != 0) {
      std::string list;
      for (int k : as_indices(resting)) list += (list.empty() ? "" : ", ") + std::to_string(k);
      return fail("parts leave in orientations {" + list + "}, which the push function's symmetry does not make equivalent");
    }
  result.final_orientations = as_indices(resting);

  // Tolerances and tail margins against the tail lag and required tolerance.
  if (required > 0)
    for (std::size_t i = 0; i < fences.size(); ++i) {
      const Fence& fence = fences[i];
      const double tolerance = std::min((fence.push_direction - fence.admissible_low).degrees(),
                                        (fence.admissible_high - fence.push_direction).degrees());
      if (!(tolerance > required))
        return fail("fence " + std::to_string(fence.index) + ": tolerance " + degrees_text(tolerance) +
                    " degrees does not exceed the required " + degrees_text(required));
      if (options.unconstrained || n == 1) continue;
      for (int k : result.resting[i]) {
        const auto& s = push.stable_orientations()[static_cast<std::size_t>(k - 1)];
        const double margin = fence.wall == Wall::left ? s.margin_ccw_degrees : s.margin_cw_degrees;
        if (!(margin > required))
          return fail("fence " + std::to_string(fence.index) + ": orientation " + std::to_string(k) + " rests on it with a tail margin of " +
                      degrees_text(margin) + " degrees, not above the required " + degrees_text(required));
      }
    }

  result.passed = true;
  std::ostringstream proof;
  proof << "every initial orientation leaves in orientation " << result.final_orientations.front();
  if (result.final_orientations.size() > 1 || push.symmetry_order() > 1)
    proof << " or one of its " << push.symmetry_order() << " symmetric equivalents";
  const bool all_exact = std::all_of(fences.begin(), fences.end(), [](const Fence& f) {
    return f.admissible_low == f.admissible_high && f.push_direction == f.admissible_low;
  });
  proof << (all_exact ? ", with every fence set exactly at its angle" : ", for every fence set anywhere inside its interval");
  result.message = proof.str();
  return result;
}

}  // namespace partfeed
