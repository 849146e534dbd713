// Monte Carlo robustness of a fence design against fence-angle errors.

#include <algorithm>
#include <cmath>
#include <random>

#include "fence/belt_model.h"
#include "partfeed/errors.h"
#include "partfeed/fence_design.h"

namespace partfeed {

Fence_noise_result simulate_fence_noise(const Push_function& push, const Fence_design& design, const Fence_options& options,
                                        double sigma_degrees, std::size_t trials, std::uint64_t seed) {
  // A larger spread is meaningless for an angle, and a huge one overflows
  // the perturbed angles to infinity.
  if (!(sigma_degrees >= 0 && sigma_degrees <= 360))
    throw Invalid_option("the fence-angle noise must lie in [0, 360] degrees");
  Fence_noise_result result;
  if (design.status != Fence_design::Status::designed || design.fences.empty()) return result;
  const auto belt = fence_detail::Belt_model::from_options(options);
  auto exit_of = [&](Wall wall) -> const Direction& {
    for (const auto& w : belt.walls)
      if (w.wall == wall) return w.exit;
    return belt.walls.front().exit;
  };
  std::mt19937_64 random(seed);
  std::normal_distribution<double> error(0.0, sigma_degrees);
  std::uniform_real_distribution<double> initial(0.0, 360.0);
  const auto& finals = design.verification.final_orientations;
  for (std::size_t trial = 0; trial < trials; ++trial) {
    std::size_t resting = push.basin_index(Direction::from_degrees(initial(random)));
    Direction previous_push = design.fences.front().push_direction + Direction::from_degrees(error(random));
    for (std::size_t i = 1; i < design.fences.size(); ++i) {
      const Fence& fence = design.fences[i];
      const Direction pushed = fence.push_direction + Direction::from_degrees(error(random));
      const Direction exit = belt.push_plan ? previous_push : exit_of(design.fences[i - 1].wall);
      resting = push.basin_index(push.stable_orientations()[resting].contact_normal + pushed - exit);
      previous_push = pushed;
    }
    ++result.trials;
    if (std::find(finals.begin(), finals.end(), static_cast<int>(resting + 1)) != finals.end()) ++result.oriented;
  }
  return result;
}

}  // namespace partfeed
