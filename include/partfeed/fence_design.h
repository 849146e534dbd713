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

// "left", "right" or "none": a static string, never null (as in the JSON).
PARTFEED_API const char* wall_name(Wall wall);

struct PARTFEED_API Fence_options {
  // Bounds on |f| in degrees; the admissible set is the open interval
  // (max(min_fence_angle, atan(fence_friction)), max_fence_angle), which must
  // not be empty. min in [0, 90), max in (0, 90], friction >= 0; ignored (but
  // still range-checked) when unconstrained.
  double min_fence_angle_degrees = 0;
  double max_fence_angle_degrees = 90;
  double fence_friction = 0;
  // 1-based stable orientation that must end against the last fence; at most
  // Push_function::size() (design_fences checks).
  std::optional<int> final_edge;
  // Any push direction, no tails: a push plan for a robot pusher.
  bool unconstrained = false;
  // Degrees short of parallel at which tails release the part, in [0, 90).
  // Every tolerance and tail margin of the design exceeds it.
  double tail_lag_degrees = 0;
  // Every tolerance and tail margin of the design exceeds this; in [0, 180).
  double min_tolerance_degrees = 0;
  // Bottleneck optimisation stops when the best achievable smallest
  // tolerance/margin is known to within this (degrees, > 0).
  double optimisation_precision_degrees = 1e-4;
  // Search limits: reported, never exceeded silently. max_fences 0 (the
  // default) grows the depth limit with the part: 2N + 2 fences for N stable
  // orientations, at least 64 (a near-regular N-gon needs N fences).
  std::size_t max_fences = 0;
  std::size_t max_states = 20'000'000;

  // Throws Invalid_option for a non-finite, out-of-range or contradictory
  // value (the ranges above). Cannot check final_edge against a part.
  void validate() const;
};

struct Fence {
  int index = 0;  // 1-based, in the order the part meets the fences
  Wall wall = Wall::none;
  Direction push_direction;        // psi, exact, belt frame (push plan: table frame)
  double push_direction_degrees = 0;  // psi in [0, 360)
  double fence_angle_degrees = 0;  // f = psi - 270 (push plan: psi)
  // psi may be set anywhere in the open interval (low, high) and the design
  // still works (the verifier proves it for all fences at once). In a push
  // plan the interval is relative to the previous push as set. The degrees
  // increase from low to high: high may exceed 360 ((270, 360), not (270, 0)).
  Direction admissible_low;
  Direction admissible_high;
  double admissible_low_degrees = 0;
  double admissible_high_degrees = 0;
  // Degrees from psi to the nearer end (180 for a push plan's free first push).
  double tolerance_degrees = 0;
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
  std::string message;                      // what was proved, or what failed and at which fence
  std::vector<int> final_orientations;      // 1-based, all equivalent under symmetry; empty when failed
  // Per fence, 1-based orientations resting on it (the first: all of them);
  // may stop short of the last fence when failed.
  std::vector<std::vector<int>> resting;
};

struct Fence_search_statistics {
  std::size_t searches = 0;        // breadth-first searches run (bottleneck optimisation)
  std::size_t states_expanded = 0;
  std::size_t layers = 0;            // deepest search
  std::size_t exact_decisions = 0;   // close calls decided in exact arithmetic
};

struct Fence_design {
  enum class Status { designed, no_design } status = Status::no_design;
  std::string reason;  // no_design: why, in a sentence
  std::vector<Fence> fences;
  int final_orientation = 0;             // 1-based stable orientation in which parts leave (0: no_design)
  Direction final_contact_normal;        // its contact normal, part frame
  // Number of equivalent final orientations: the push function's symmetry
  // order, or 1 when its approximate symmetry failed verification and the
  // design was redone without it.
  int symmetry_order = 1;
  double smallest_margin_degrees = 0;    // min over fences of tolerance and tail margin, degrees
  Fence_verification verification;
  Fence_search_statistics statistics;
};

// The shortest fence design that orients `push`'s part up to symmetry under
// `options`, or a no_design result saying why. Among shortest designs, the
// one whose smallest tolerance or tail margin is largest (to within
// options.optimisation_precision_degrees). Every design returned has passed
// verify_fence_design. Throws Invalid_option as options.validate() does and
// for a final_edge past push.size(); Limit_exceeded when the search reaches
// its depth limit (see max_fences) or max_states before it finds a design or
// proves there is none; std::logic_error if a design fails verification (a
// bug in the search or the verifier).
PARTFEED_API Fence_design design_fences(const Push_function& push, const Fence_options& options = Fence_options());

// Independent exact check (it shares no code with the search): propagates the
// whole circle of initial orientations through the fences, with every fence
// anywhere in its admissible interval, and checks that one orientation (up to
// symmetry) comes out and that every push direction lies in its wall's range
// and within the options' limits, and every tolerance and tail margin exceeds
// the tail lag and the minimum tolerance. It does not check
// options.final_edge. A failed check is a result (passed false, message),
// never an exception; an empty `fences`, or a Fence::wall that does not
// match its psi, fails. Throws Invalid_option as options.validate() does.
PARTFEED_API Fence_verification verify_fence_design(const Push_function& push, const std::vector<Fence>& fences,
                                       const Fence_options& options = Fence_options());

// Fences set exactly at `push_directions` (in the order the part meets them)
// with no tolerance: their admissible intervals are the single points, so
// verify_fence_design checks the nominal design only. Walls follow from psi
// (Wall::none for a push plan; otherwise left for psi above 270 degrees,
// right for any other, which the verifier rejects unless in (180, 270)).
// Tolerances, tail margins and resting orientations stay 0 and empty. For
// checking published or hand-made designs. Throws nothing but std::bad_alloc.
PARTFEED_API std::vector<Fence> fences_at(const std::vector<Direction>& push_directions, bool push_plan = false);

struct Fence_noise_result {
  std::size_t trials = 0;
  std::size_t oriented = 0;  // ended in one of the design's final orientations
  double share() const { return trials ? static_cast<double>(oriented) / static_cast<double>(trials) : 0.0; }
};

// Monte Carlo under the model of MODEL.md section 3 (the tail lag of
// `options`, which should be those of the design): each trial draws a uniform
// initial orientation and perturbs every fence angle by a normal error of
// `sigma_degrees` (>= 0). A no_design result gives zero trials. Deterministic
// for a given seed and standard library. Throws Invalid_option unless
// 0 <= sigma_degrees <= 360; precondition as for verify_fence_design.
PARTFEED_API Fence_noise_result simulate_fence_noise(const Push_function& push, const Fence_design& design, const Fence_options& options,
                                        double sigma_degrees, std::size_t trials, std::uint64_t seed = 1);

}  // namespace partfeed
