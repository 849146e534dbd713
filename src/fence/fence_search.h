#pragma once
// Backward breadth-first search over states (arc of arrival directions, wall)
// at a threshold q: it finds a shortest design whose every fence has an
// admissible interval wider than 2q and every tail margin above q, or proves
// that none exists.

#include <cstddef>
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

struct Search_problem {
  const Push_function* push = nullptr;
  const Belt_model* belt = nullptr;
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
};

Search_outcome search_fences(const Search_problem& problem, double threshold_degrees);

}  // namespace partfeed::fence_detail
