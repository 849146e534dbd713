#include "belt_simulation.h"

#include <algorithm>
#include <random>
#include <sstream>

#include "support/random_parts.h"

namespace partfeed::test {

namespace {

// Arrival direction at fence i + 1 of a part resting on `stable` after fence i.
double arrival(double stable, const std::vector<double>& psi, const std::vector<Wall>& walls, bool push_plan,
               std::size_t i) {
  const double reference = push_plan ? psi[i] : exit_degrees(walls[i]);
  return stable + (psi[i + 1] - reference);
}

std::string list(const std::vector<double>& values) {
  std::ostringstream out;
  out.precision(12);
  out << "[";
  for (std::size_t i = 0; i < values.size(); ++i) out << (i ? ", " : "") << values[i];
  out << "]";
  return out.str();
}

}  // namespace

Belt_run run_belt(const Numeric_push& push, const std::vector<double>& psi, const std::vector<Wall>& walls,
                  bool push_plan, std::size_t samples) {
  Belt_run run;
  run.samples = samples;
  run.final_counts.assign(push.size(), 0);
  const std::vector<double>& stable = push.stable_degrees();
  for (std::size_t k = 0; k < samples; ++k) {
    const double theta1 = (static_cast<double>(k) + 0.5) * 360.0 / static_cast<double>(samples);
    std::size_t resting = push.push_index(theta1);
    for (std::size_t i = 0; i + 1 < psi.size(); ++i) {
      const double theta = arrival(stable[resting], psi, walls, push_plan, i);
      run.smallest_boundary_distance = std::min(run.smallest_boundary_distance, push.distance_to_boundary(theta));
      resting = push.push_index(theta);
    }
    ++run.final_counts[resting];
  }
  return run;
}

std::vector<std::vector<std::size_t>> resting_sets(const Numeric_push& push, const std::vector<double>& psi,
                                                   const std::vector<Wall>& walls, bool push_plan,
                                                   double* smallest_boundary_distance) {
  std::vector<std::vector<std::size_t>> sets;
  std::vector<std::size_t> current(push.size());
  for (std::size_t j = 0; j < push.size(); ++j) current[j] = j;
  double smallest = 360;
  if (!psi.empty()) sets.push_back(current);
  for (std::size_t i = 0; i + 1 < psi.size(); ++i) {
    std::vector<std::size_t> next;
    for (std::size_t j : current) {
      const double theta = arrival(push.stable_degrees()[j], psi, walls, push_plan, i);
      smallest = std::min(smallest, push.distance_to_boundary(theta));
      next.push_back(push.push_index(theta));
    }
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    current = next;
    sets.push_back(current);
  }
  if (smallest_boundary_distance) *smallest_boundary_distance = smallest;
  return sets;
}

std::vector<std::vector<std::size_t>> interval_resting_sets(const Numeric_push& push,
                                                            const std::vector<double>& psi,
                                                            const std::vector<double>& low,
                                                            const std::vector<double>& high,
                                                            const std::vector<Wall>& walls, bool push_plan,
                                                            double shrink) {
  std::vector<std::vector<std::size_t>> sets;
  const std::size_t n = push.size();
  std::vector<std::size_t> current(n);
  for (std::size_t j = 0; j < n; ++j) current[j] = j;
  if (!psi.empty()) sets.push_back(current);
  for (std::size_t i = 0; i + 1 < psi.size(); ++i) {
    const double reference = push_plan ? psi[i] : exit_degrees(walls[i]);
    const double width = normalized_degrees(high[i + 1] - low[i + 1]);
    std::vector<bool> reached(n, false);
    for (std::size_t j : current) {
      const double a = push.stable_degrees()[j] + low[i + 1] - reference + shrink;
      const double w = width - 2 * shrink;
      if (w <= 0) continue;
      // Basins met by [a, a + w]: the one containing a, and every basin that
      // begins inside (a, a + w].
      reached[push.push_index(a)] = true;
      for (std::size_t k = 0; k < n; ++k)
        if (normalized_degrees(push.basin_begin_degrees()[k] - a) <= w) reached[k] = true;
    }
    current.clear();
    for (std::size_t k = 0; k < n; ++k)
      if (reached[k]) current.push_back(k);
    sets.push_back(current);
  }
  return sets;
}

bool orients(const Numeric_push& push, const std::vector<double>& psi, const std::vector<Wall>& walls,
             bool push_plan) {
  auto sets = resting_sets(push, psi, walls, push_plan);
  if (sets.empty()) return false;
  const auto& last = sets.back();
  for (std::size_t j : last)
    if (!push.equivalent(last.front(), j)) return false;
  return !last.empty();
}

Belt_check check_design_on_belt(const Numeric_push& push, const Fence_design& design, bool push_plan,
                                std::size_t samples, std::size_t perturbed_samples, std::size_t random_patterns,
                                std::uint64_t seed) {
  Belt_check check;
  const std::size_t m = design.fences.size();
  std::vector<double> psi(m), tolerance(m);
  std::vector<Wall> walls(m);
  for (std::size_t i = 0; i < m; ++i) {
    psi[i] = design.fences[i].push_direction_degrees;
    tolerance[i] = design.fences[i].tolerance_degrees;
    walls[i] = design.fences[i].wall;
  }
  std::vector<bool> allowed(push.size(), false);
  for (int f : design.verification.final_orientations)
    if (f >= 1 && static_cast<std::size_t>(f) <= push.size()) allowed[static_cast<std::size_t>(f - 1)] = true;

  // Perturbation patterns: factors in [-0.9, 0.9] of each fence's tolerance.
  std::vector<std::vector<double>> patterns;
  patterns.push_back(std::vector<double>(m, 0.0));
  patterns.push_back(std::vector<double>(m, -0.9));
  patterns.push_back(std::vector<double>(m, 0.9));
  {
    std::vector<double> alternating(m), alternating2(m);
    for (std::size_t i = 0; i < m; ++i) {
      alternating[i] = (i % 2) ? 0.9 : -0.9;
      alternating2[i] = -alternating[i];
    }
    patterns.push_back(alternating);
    patterns.push_back(alternating2);
  }
  for (std::size_t i = 0; i < m; ++i)
    for (double s : {-0.9, 0.9}) {
      std::vector<double> one(m, 0.0);
      one[i] = s;
      patterns.push_back(one);
    }
  Rng rng(seed);
  for (std::size_t r = 0; r < random_patterns; ++r) {
    std::vector<double> p(m);
    for (std::size_t i = 0; i < m; ++i) p[i] = -0.9 + 1.8 * uniform_unit(rng);
    patterns.push_back(p);
  }

  for (std::size_t pi = 0; pi < patterns.size(); ++pi) {
    const std::vector<double>& pattern = patterns[pi];
    std::vector<double> perturbed(m);
    for (std::size_t i = 0; i < m; ++i) {
      const double delta = pattern[i] * tolerance[i];
      if (push_plan) {
        // Turn relative to the previous push as set.
        perturbed[i] = i == 0 ? psi[0] + delta : perturbed[i - 1] + (psi[i] - psi[i - 1]) + delta;
      } else {
        perturbed[i] = psi[i] + delta;
      }
    }
    const std::size_t n_samples = pi == 0 ? samples : perturbed_samples;
    Belt_run run = run_belt(push, perturbed, walls, push_plan, n_samples);
    double set_distance = 360;
    auto sets = resting_sets(push, perturbed, walls, push_plan, &set_distance);
    ++check.patterns;
    check.samples += n_samples;
    check.smallest_boundary_distance =
        std::min({check.smallest_boundary_distance, run.smallest_boundary_distance, set_distance});
    std::ostringstream problem;
    for (std::size_t j = 0; j < push.size(); ++j)
      if (run.final_counts[j] && !allowed[j])
        problem << "sampled parts end in orientation " << j + 1 << " (" << run.final_counts[j] << " of " << n_samples
                << "), not in the design's final orientations; ";
    if (!sets.empty()) {
      for (std::size_t j : sets.back())
        if (!allowed[j]) problem << "resting-set propagation reaches orientation " << j + 1 << "; ";
    }
    if (!push_plan) {
      for (std::size_t i = 0; i < m; ++i)
        if (wall_of_push(perturbed[i]) != walls[i])
          problem << "perturbed fence " << i + 1 << " leaves its wall's range (psi " << perturbed[i] << "); ";
    }
    if (!problem.str().empty() && check.passed) {
      check.passed = false;
      std::ostringstream out;
      out.precision(12);
      out << "pattern " << pi << " (factors " << list(pattern) << ", psi " << list(perturbed)
          << ", smallest boundary distance " << std::min(run.smallest_boundary_distance, set_distance)
          << " degrees): " << problem.str();
      check.message = out.str();
    }
  }
  return check;
}

}  // namespace partfeed::test
