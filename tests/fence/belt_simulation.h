#pragma once
// A sampled belt simulation of fence designs (MODEL.md section 3), with the
// oracle's own numeric push function (fence_oracle.h), independent of the
// library's fence code:
//
//   theta_1 uniform; the part rests on F(theta_1) after fence 1;
//   theta_{i+1} = F(theta_i) + (psi_{i+1} - e_{wall(i)})   (belt, tails)
//   theta_{i+1} = F(theta_i) + (psi_{i+1} - psi_i)          (push plan)
//
// plus the same propagation on sets of stable orientations (exact up to the
// numeric basin boundaries), and a check of a returned design with every
// fence perturbed within +-0.9 of its tolerance.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fence_oracle.h"
#include "partfeed/fence_design.h"

namespace partfeed::test {

struct Belt_run {
  std::size_t samples = 0;
  std::vector<std::size_t> final_counts;  // per stable orientation (0-based)
  // Smallest distance (degrees) from an arrival direction to a basin
  // boundary over all samples and fences (after the first): how far the run
  // is from a numerically ambiguous push.
  double smallest_boundary_distance = 360;
};

// Samples theta_1 = (k + 0.5) * 360 / samples and propagates each through
// the pushes. `walls[i]` is fence i's wall (ignored for push plans).
Belt_run run_belt(const Numeric_push& push, const std::vector<double>& psi_degrees, const std::vector<Wall>& walls,
                  bool push_plan, std::size_t samples);

// Resting sets: for each fence, the 0-based stable orientations that can rest
// on it (fence 1: all of them). `smallest_boundary_distance` as above.
std::vector<std::vector<std::size_t>> resting_sets(const Numeric_push& push, const std::vector<double>& psi_degrees,
                                                   const std::vector<Wall>& walls, bool push_plan,
                                                   double* smallest_boundary_distance = nullptr);

// Resting sets over every setting of the fences inside their admissible
// intervals (low_i, high_i), degrees: fence 1 holds every orientation; a part
// resting on j at fence i can rest at fence i + 1 on every basin that meets
// the open arc of arrival directions j + (low_{i+1}, high_{i+1}) - e_i (push
// plan: minus psi_i, the interval being relative to the previous push as
// set). The arc is shrunk by `shrink_degrees` at both ends, because interval
// ends lie exactly on basin boundaries. The settings of different fences are
// independent, so this is the exact union over all admissible settings.
std::vector<std::vector<std::size_t>> interval_resting_sets(const Numeric_push& push,
                                                            const std::vector<double>& psi_degrees,
                                                            const std::vector<double>& low_degrees,
                                                            const std::vector<double>& high_degrees,
                                                            const std::vector<Wall>& walls, bool push_plan,
                                                            double shrink_degrees = 1e-7);

// The last resting set is a single symmetry class.
bool orients(const Numeric_push& push, const std::vector<double>& psi_degrees, const std::vector<Wall>& walls,
             bool push_plan);

struct Belt_check {
  bool passed = true;
  std::string message;        // first failure, with the pattern and outcome
  std::size_t patterns = 0;   // perturbation patterns tried
  std::size_t samples = 0;    // total simulated parts
  double smallest_boundary_distance = 360;
};

// Checks a returned design: unperturbed with `samples` initial orientations,
// then with the fences perturbed by +-0.9 tolerance (all low, all high,
// alternating, each fence alone at either extreme, and `random_patterns`
// uniform patterns), `perturbed_samples` each; every outcome must be in
// design.verification.final_orientations and every resting set must end in
// one symmetry class. In a push plan the tolerance applies to the turn from
// the previous push as set.
Belt_check check_design_on_belt(const Numeric_push& push, const Fence_design& design, bool push_plan,
                                std::size_t samples = 3600, std::size_t perturbed_samples = 720,
                                std::size_t random_patterns = 16, std::uint64_t seed = 1);

}  // namespace partfeed::test
