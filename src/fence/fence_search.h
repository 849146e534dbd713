#pragma once
// Backward breadth-first search over states (arc of arrival directions, wall)
// at a threshold q: it finds a shortest design whose every fence has an
// admissible interval wider than 2q and every tail margin above q, or proves
// that none exists.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "fence/belt_model.h"
#include "partfeed/push_function.h"

namespace partfeed::fence_detail {

// A state: the arrival arc [m_start, m_(start + length)) of a fence, a union
// of `length` consecutive basins, and the index of that fence's wall in
// Belt_model::walls.
struct Arc_state {
  std::size_t wall_slot = 0;
  std::size_t start = 0;
  std::size_t length = 0;
};

// The part's and the belt's angles, exact and in doubles, as every search at
// any threshold uses them (built once per design by make_angle_tables).
struct Angle_tables;
std::shared_ptr<const Angle_tables> make_angle_tables(const Push_function& push, const Belt_model& belt);

struct Search_problem {
  const Push_function* push = nullptr;
  const Belt_model* belt = nullptr;
  std::shared_ptr<const Angle_tables> angles;  // of push and belt; built per search when empty
  std::vector<std::size_t> final_basins;  // 0-based basins that may end the design
  std::size_t period_basins = 1;          // basins per symmetry period: the goal arc's size
  std::size_t max_fences = 64;
  std::size_t max_states = 20'000'000;
};

struct Search_outcome {
  bool found = false;
  bool limit_reached = false;
  std::string limit_message;
  std::vector<Arc_state> fences;  // from the first fence the part meets to the last
  std::size_t states_expanded = 0;
  std::size_t layers = 0;
  std::size_t exact_decisions = 0;  // close calls the doubles could not settle
  // Every threshold test the search takes (in doubles, or exactly near a
  // tie) asks whether a tolerance or margin exceeds q, and the answer only
  // turns from yes to no as q grows. This is the largest value among the
  // "no" answers that steered the search (to within 1e-12 degrees; q itself
  // for one decided exactly; minus infinity when there were none). At every
  // threshold in (this value, q] the search runs step for step the same,
  // with the same outcome.
  double largest_failed_value_degrees = 0;
};

Search_outcome search_fences(const Search_problem& problem, double threshold_degrees);

// The smallest tolerance or tail margin (degrees) along a path of states
// that search_fences found, with the margins of every edge its state arcs
// hold, in doubles as the search measures them (to within 1e-12 degrees of
// the exact design's values).
double path_quality_degrees(const Search_problem& problem, const std::vector<Arc_state>& path);

}  // namespace partfeed::fence_detail
