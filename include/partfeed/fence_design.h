#pragma once
// Fence design on a conveyor belt (seed 000, made exact and complete as in
// MODEL.md section 3). Belt frame: the belt carries parts toward +y, x runs
// across it, angles are counter-clockwise from +x. Fence i pushes the part in
// direction psi_i; psi in (270, 360) hangs from the left wall, (180, 270)
// from the right wall; the fence angle is f = psi - 270.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "partfeed/direction.h"
#include "partfeed/push_function.h"
#include "partfeed/export.h"

namespace partfeed {

enum class Wall { left, right, none };  // none: a push plan (no belt)

PARTFEED_API const char* wall_name(Wall wall);

struct PARTFEED_API Fence_options {
  // Bounds on |f| in degrees; the admissible set is the open interval
  // (max(min_fence_angle, atan(fence_friction)), max_fence_angle).
  double min_fence_angle_degrees = 0;
  double max_fence_angle_degrees = 90;
  double fence_friction = 0;
  // 1-based stable orientation that must end against the last fence.
  std::optional<int> final_edge;
  // Any push direction, no tails: a push plan for a robot pusher.
  bool unconstrained = false;
  // Degrees short of parallel at which tails release the part. Every
  // tolerance and tail margin of the design exceeds it.
  double tail_lag_degrees = 0;
  // Every tolerance and tail margin of the design exceeds this.
  double min_tolerance_degrees = 0;
  // Bottleneck optimisation stops when the best achievable smallest
  // tolerance/margin is known to within this.
  double optimisation_precision_degrees = 1e-4;
  // Search limits: reported, never exceeded silently.
  std::size_t max_fences = 64;
  std::size_t max_states = 20'000'000;

  // Throws Invalid_option for out-of-range or contradictory values.
  void validate() const;
};

struct Fence {
  int index = 0;  // 1-based, in the order the part meets the fences
  Wall wall = Wall::none;
  Direction push_direction;        // psi, exact, belt frame (push plan: table frame)
  double push_direction_degrees = 0;
  double fence_angle_degrees = 0;  // f = psi - 270 (push plan: psi)
  // psi may be set anywhere in the open interval (low, high) and the design
  // still works (the verifier proves it for all fences at once). In a push
  // plan the interval is relative to the previous push as set.
  Direction admissible_low;
  Direction admissible_high;
  double admissible_low_degrees = 0;
  double admissible_high_degrees = 0;
  double tolerance_degrees = 0;    // distance from psi to the nearer end
  // Smallest basin margin, on the side the tail turns the part, of the
  // edges that can rest on this fence (no tails in a push plan: 0).
  double tail_margin_degrees = 0;
  // 1-based stable orientations that can rest on this fence for some setting
  // of every fence inside its admissible interval (a superset of those at
  // the angles as set).
  std::vector<int> resting_orientations;
};

struct Fence_verification {
  bool passed = false;
  std::string message;                      // what was proved, or what failed
  std::vector<int> final_orientations;      // 1-based, all equivalent under symmetry
  std::vector<std::vector<int>> resting;    // per fence, 1-based orientations resting on it
};

struct Fence_search_statistics {
  std::size_t searches = 0;        // breadth-first searches run (bottleneck optimisation)
  std::size_t states_expanded = 0;
  std::size_t layers = 0;            // deepest search
  std::size_t exact_decisions = 0;   // close calls decided in exact arithmetic
};

struct Fence_design {
  enum class Status { designed, no_design } status = Status::no_design;
  std::string reason;  // why no design exists
  std::vector<Fence> fences;
  int final_orientation = 0;             // 1-based stable orientation in which parts leave
  Direction final_contact_normal;        // its contact normal, part frame
  int symmetry_order = 1;                // number of equivalent final orientations
  double smallest_margin_degrees = 0;    // min over fences of tolerance and tail margin
  Fence_verification verification;
  Fence_search_statistics statistics;
};

// The shortest fence design that orients `push`'s part up to symmetry under
// `options`, or a no_design result saying why. Among shortest designs, the
// one whose smallest tolerance or tail margin is largest (to within
// options.optimisation_precision_degrees). Every design returned has passed
// verify_fence_design. Throws Invalid_option, and Limit_exceeded when the
// search reaches options.max_fences or max_states.
PARTFEED_API Fence_design design_fences(const Push_function& push, const Fence_options& options = Fence_options());

// Independent exact check (it shares no code with the search): propagates the
// whole circle of initial orientations through the fences, with every fence
// anywhere in its admissible interval, and checks that one orientation (up to
// symmetry) comes out and that every push direction lies in its wall's range
// and within the options' limits, and every tolerance and tail margin exceeds
// the tail lag and the minimum tolerance.
PARTFEED_API Fence_verification verify_fence_design(const Push_function& push, const std::vector<Fence>& fences,
                                       const Fence_options& options = Fence_options());

// Fences set exactly at `push_directions` (in the order the part meets them)
// with no tolerance: their admissible intervals are the single points, so
// verify_fence_design checks the nominal design only. Walls follow from psi
// (Wall::none for a push plan). For checking published or hand-made designs.
PARTFEED_API std::vector<Fence> fences_at(const std::vector<Direction>& push_directions, bool push_plan = false);

struct Fence_noise_result {
  std::size_t trials = 0;
  std::size_t oriented = 0;  // ended in one of the design's final orientations
  double share() const { return trials ? static_cast<double>(oriented) / static_cast<double>(trials) : 0.0; }
};

// Monte Carlo: each trial draws a uniform initial orientation and perturbs
// every fence angle by a normal error of `sigma_degrees`. Deterministic for a
// given seed.
PARTFEED_API Fence_noise_result simulate_fence_noise(const Push_function& push, const Fence_design& design, const Fence_options& options,
                                        double sigma_degrees, std::size_t trials, std::uint64_t seed = 1);

}  // namespace partfeed
