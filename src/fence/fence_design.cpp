#include "partfeed/fence_design.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "fence/arc_geometry.h"
#include "fence/belt_model.h"
#include "fence/fence_search.h"
#include "partfeed/errors.h"

namespace partfeed {

using fence_detail::Arc_state;
using fence_detail::Belt_model;
using fence_detail::Open_arc;

namespace {

std::string degrees_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

const char* wall_name(Wall wall) {
  switch (wall) {
    case Wall::left:
      return "left";
    case Wall::right:
      return "right";
    default:
      return "none";
  }
}

void Fence_options::validate() const {
  auto finite = [](double v, const char* name) {
    if (!std::isfinite(v)) throw Invalid_option(std::string(name) + " must be a finite number");
  };
  finite(min_fence_angle_degrees, "the minimum fence angle");
  finite(max_fence_angle_degrees, "the maximum fence angle");
  finite(fence_friction, "the fence friction");
  finite(tail_lag_degrees, "the tail lag");
  finite(min_tolerance_degrees, "the minimum tolerance");
  if (min_fence_angle_degrees < 0 || min_fence_angle_degrees >= 90)
    throw Invalid_option("the minimum fence angle must lie in [0, 90) degrees");
  if (max_fence_angle_degrees <= 0 || max_fence_angle_degrees > 90)
    throw Invalid_option("the maximum fence angle must lie in (0, 90] degrees");
  if (fence_friction < 0) throw Invalid_option("the fence friction must not be negative");
  const auto bounds = fence_detail::fence_angle_bounds(*this);
  if (!unconstrained && bounds.low >= bounds.high)
    throw Invalid_option("no fence angle is admissible: the lower bound " + degrees_text(bounds.low) +
                         " degrees (minimum fence angle or atan(friction)) is not below the maximum " +
                         degrees_text(bounds.high) + " degrees");
  if (tail_lag_degrees < 0 || tail_lag_degrees >= 90) throw Invalid_option("the tail lag must lie in [0, 90) degrees");
  if (min_tolerance_degrees < 0 || min_tolerance_degrees >= 180)
    throw Invalid_option("the minimum tolerance must lie in [0, 180) degrees");
  if (final_edge && *final_edge < 1) throw Invalid_option("the final edge is a 1-based stable orientation index");
  if (!(optimisation_precision_degrees > 0)) throw Invalid_option("the optimisation precision must be positive");
}

namespace {

struct Design_context {
  const Push_function& push;
  const Fence_options& options;
  Belt_model belt;
};

// The admissible open interval of psi for each fence along the search's path
// of states, and the fences set at its middle.
std::vector<Fence> fences_from_path(const Design_context& context, const std::vector<Arc_state>& path) {
  const Push_function& push = context.push;
  const std::size_t n = push.size();
  std::vector<Fence> fences;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const auto& wall = context.belt.walls[path[i].wall_slot];
    // A push plan's first push is free: the circle minus the opposite
    // direction, so that psi = 0 lies strictly inside it.
    Open_arc window = context.belt.push_plan ? Open_arc::full_circle(Direction(-1, 0)) : Open_arc{wall.psi_low, wall.psi_high};
    if (i > 0 && path[i].length < n) {
      const Arc_state& previous = path[i - 1];
      const Arc_state& current = path[i];
      const Direction& previous_exit = context.belt.push_plan ? fences.back().push_direction
                                                              : context.belt.walls[previous.wall_slot].exit;
      // psi = e + t with the image [s_a, s_last] + t strictly inside the arc.
      const Direction& first_image = push.stable_orientations()[previous.start].contact_normal;
      const Direction& last_image = push.stable_orientations()[(previous.start + previous.length - 1) % n].contact_normal;
      const Open_arc fit{previous_exit + push.maximum(current.start) - first_image,
                         previous_exit + push.maximum((current.start + current.length) % n) - last_image};
      window = context.belt.push_plan ? fit : fence_detail::widest_common_arc(fit, window);
    }
    Fence fence;
    fence.index = static_cast<int>(i + 1);
    fence.wall = wall.wall;
    fence.push_direction = fence_detail::middle_of(window);
    fence.push_direction_degrees = fence.push_direction.degrees();
    fence.fence_angle_degrees = context.belt.push_plan ? fence.push_direction_degrees : fence.push_direction_degrees - 270.0;
    fence.admissible_low = window.low;
    fence.admissible_high = window.high;
    // The interval as increasing numbers: (270, 360), not (270, 0).
    fence.admissible_low_degrees = window.low.degrees();
    fence.admissible_high_degrees = fence.admissible_low_degrees + window.width_degrees();
    fence.tolerance_degrees = window.is_full ? 180.0 : fence_detail::distance_to_nearer_end(window, fence.push_direction);
    fences.push_back(std::move(fence));
  }
  return fences;
}

double tail_margin(const Push_function& push, const Fence& fence, const std::vector<int>& resting) {
  double margin = 360.0;
  for (int j : resting) {
    const auto& s = push.stable_orientations()[static_cast<std::size_t>(j - 1)];
    margin = std::min(margin, fence.wall == Wall::left ? s.margin_ccw_degrees : s.margin_cw_degrees);
  }
  return margin;
}

fence_detail::Search_problem search_problem(const Design_context& context, int symmetry_order) {
  fence_detail::Search_problem problem;
  problem.push = &context.push;
  problem.belt = &context.belt;
  problem.angles = fence_detail::make_angle_tables(context.push, context.belt);
  const std::size_t n = context.push.size();
  if (context.options.final_edge) {
    problem.final_basins = {static_cast<std::size_t>(*context.options.final_edge - 1)};
  } else {
    for (std::size_t j = 0; j < n; ++j) problem.final_basins.push_back(j);
  }
  problem.period_basins = n / static_cast<std::size_t>(symmetry_order);
  problem.max_fences = context.options.max_fences != 0 ? context.options.max_fences
                                                       : std::max<std::size_t>(64, 2 * n + 2);
  problem.max_states = context.options.max_states;
  return problem;
}

fence_detail::Search_outcome counted_search(const fence_detail::Search_problem& problem, double threshold,
                                            Fence_search_statistics& statistics) {
  fence_detail::Search_outcome outcome = fence_detail::search_fences(problem, threshold);
  ++statistics.searches;
  statistics.states_expanded += outcome.states_expanded;
  statistics.layers = std::max(statistics.layers, outcome.layers);
  statistics.exact_decisions += outcome.exact_decisions;
  return outcome;
}

// A search whose limits are the user's: reaching one is an error.
fence_detail::Search_outcome checked_search(const fence_detail::Search_problem& problem, double threshold,
                                            Fence_search_statistics& statistics) {
  fence_detail::Search_outcome outcome = counted_search(problem, threshold, statistics);
  if (outcome.limit_reached) throw Limit_exceeded(outcome.limit_message);
  return outcome;
}

std::string no_design_reason(const Design_context& context, double base_threshold, const fence_detail::Search_problem& problem,
                             Fence_search_statistics& statistics) {
  std::string reason = "no sequence of fences orients the part under these constraints (the search explored every state)";
  if (base_threshold > 0) {
    const auto relaxed = checked_search(problem, 0.0, statistics);
    if (relaxed.found)
      reason = "no design has every tolerance and tail margin above " + degrees_text(base_threshold) +
               " degrees; without that requirement the shortest design has " + std::to_string(relaxed.fences.size()) +
               " fences";
  }
  if (context.options.final_edge) reason += "; the final edge is fixed to orientation " + std::to_string(*context.options.final_edge);
  return reason;
}

// No design can beat this: the first fence sees every edge, and every
// fence's tolerance is at most half its wall's range.
double quality_upper_bound(const Design_context& context) {
  if (context.belt.push_plan) return 180.0;
  double best_wall = 0;
  for (const auto& wall : context.belt.walls) {
    double worst_edge = 360.0;
    if (context.push.size() > 1)
      for (const auto& s : context.push.stable_orientations())
        worst_edge = std::min(worst_edge, wall.tail_turns_ccw ? s.margin_ccw_degrees : s.margin_cw_degrees);
    best_wall = std::max(best_wall, std::min(worst_edge, 0.5 * (wall.psi_high - wall.psi_low).degrees()));
  }
  return best_wall;
}

// Far above the rounding of a search's tolerances and margins (below 1e-12
// degrees) and of its exact threshold (1e-12 degrees), far below any
// optimisation precision that matters.
constexpr double failed_value_slack_degrees = 1e-9;

Fence_design design_with_symmetry(const Design_context& context, int symmetry_order) {
  Fence_design design;
  design.symmetry_order = symmetry_order;
  const Fence_options& options = context.options;
  const auto problem = search_problem(context, symmetry_order);
  const double base_threshold = std::max(options.min_tolerance_degrees, options.tail_lag_degrees);

  fence_detail::Search_outcome best = checked_search(problem, base_threshold, design.statistics);
  if (!best.found) {
    design.status = Fence_design::Status::no_design;
    design.reason = no_design_reason(context, base_threshold, problem, design.statistics);
    return design;
  }
  // Bottleneck among shortest designs: the largest threshold at which the
  // shortest length is still reached (the length never drops as q grows).
  // Each design found lifts the lower bound to its own bottleneck.
  const std::size_t shortest = best.fences.size();
  // A bisection step only asks whether the shortest length is still reached,
  // so it never looks deeper; reaching a limit there means "not reached".
  fence_detail::Search_problem bisection_problem = problem;
  bisection_problem.max_fences = shortest;
  double feasible = std::max(base_threshold, fence_detail::path_quality_degrees(problem, best.fences));
  double infeasible = quality_upper_bound(context) + options.optimisation_precision_degrees;
  // After a failed bisection step that followed a successful one, the next
  // step asks for any design better than the best found so far: when none
  // exists, that design is optimal and the bisection ends at once.
  bool improved_since_probe = false, probe_best = false;
  while (infeasible - feasible > options.optimisation_precision_degrees) {
    const bool probe = probe_best;
    probe_best = false;
    const double middle = probe ? feasible + failed_value_slack_degrees : 0.5 * (feasible + infeasible);
    auto outcome = counted_search(bisection_problem, middle, design.statistics);
    if (outcome.found && outcome.fences.size() == shortest) {
      feasible = std::max(middle, fence_detail::path_quality_degrees(problem, outcome.fences));
      best = std::move(outcome);
      if (!probe) improved_since_probe = true;
    } else {
      // The failed search would have run the same at every threshold above
      // the largest tolerance or margin it found not above `middle`, so no
      // shortest design has a smallest tolerance or margin above that value
      // either (a tighter bound than `middle`; the slack covers rounding).
      const double bound = outcome.largest_failed_value_degrees + failed_value_slack_degrees;
      infeasible = bound < middle - 1e-10 ? std::max(bound, feasible) : middle;
      probe_best = improved_since_probe;
      improved_since_probe = false;
    }
  }

  design.status = Fence_design::Status::designed;
  design.fences = fences_from_path(context, best.fences);
  const std::size_t final_basin = best.fences.back().start;
  design.final_orientation = static_cast<int>(final_basin + 1);
  design.final_contact_normal = context.push.stable_orientations()[final_basin].contact_normal;
  design.verification = verify_fence_design(context.push, design.fences, options);
  if (design.verification.passed) {
    design.smallest_margin_degrees = 360.0;
    for (std::size_t i = 0; i < design.fences.size(); ++i) {
      Fence& fence = design.fences[i];
      fence.resting_orientations = design.verification.resting[i];
      fence.tail_margin_degrees = context.belt.push_plan ? 0.0 : tail_margin(context.push, fence, fence.resting_orientations);
      design.smallest_margin_degrees = std::min(design.smallest_margin_degrees, fence.tolerance_degrees);
      if (!context.belt.push_plan)
        design.smallest_margin_degrees = std::min(design.smallest_margin_degrees, fence.tail_margin_degrees);
    }
  }
  return design;
}

}  // namespace

Fence_design design_fences(const Push_function& push, const Fence_options& options) {
  options.validate();
  if (options.final_edge && static_cast<std::size_t>(*options.final_edge) > push.size())
    throw Invalid_option("the final edge " + std::to_string(*options.final_edge) + " does not exist: the part has " +
                         std::to_string(push.size()) + " stable orientations");
  const Design_context context{push, options, Belt_model::from_options(options)};
  Fence_design design = design_with_symmetry(context, push.symmetry_order());
  if (design.status == Fence_design::Status::designed && !design.verification.passed && !push.symmetry_is_exact()) {
    // The symmetry holds only to within rounding and this design relied on
    // it more closely than the outline allows: design without it.
    Fence_search_statistics earlier = design.statistics;
    design = design_with_symmetry(context, 1);
    design.statistics.searches += earlier.searches;
    design.statistics.states_expanded += earlier.states_expanded;
    design.statistics.exact_decisions += earlier.exact_decisions;
  }
  if (design.status == Fence_design::Status::designed && !design.verification.passed)
    throw std::logic_error("fence design failed its verification: " + design.verification.message);
  return design;
}

}  // namespace partfeed
