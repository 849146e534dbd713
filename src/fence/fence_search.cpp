#include "fence/fence_search.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace partfeed::fence_detail {

namespace {

constexpr double two_pi = 2 * M_PI;
// Decisions closer than this (radians) to a tie are taken exactly; farther
// ones are safe in doubles, whose error here is below 1e-13.
constexpr double numeric_doubt = 1e-9;

double normalized(double radians) {
  double r = std::fmod(radians, two_pi);
  if (r < 0) r += two_pi;
  return r;
}

struct Base_angle {
  Direction exact;
  double radians = 0;
};

// A signed sum of base angles: its value in doubles for the fast path, its
// exact direction on demand for close calls.
class Angle_sum {
 public:
  Angle_sum& plus(const Base_angle& a) { return add(a, false); }
  Angle_sum& minus(const Base_angle& a) { return add(a, true); }
  double radians() const { return normalized(radians_); }
  Direction exact() const {
    Direction value;
    for (std::size_t i = 0; i < count_; ++i) value = negative_[i] ? value - terms_[i]->exact : value + terms_[i]->exact;
    return value;
  }

 private:
  Angle_sum& add(const Base_angle& a, bool negative) {
    terms_[count_] = &a;
    negative_[count_] = negative;
    ++count_;
    radians_ += negative ? -a.radians : a.radians;
    return *this;
  }
  std::array<const Base_angle*, 6> terms_{};
  std::array<bool, 6> negative_{};
  std::size_t count_ = 0;
  double radians_ = 0;
};

bool near_wrap(double r) { return r < numeric_doubt || r > two_pi - numeric_doubt; }


// Angle values in [0, 360): x < y.
bool angle_less(const Angle_sum& x, const Angle_sum& y, std::size_t& exact_decisions) {
  const double a = x.radians(), b = y.radians();
  if (!near_wrap(a) && !near_wrap(b) && std::abs(a - b) > numeric_doubt) return a < b;
  ++exact_decisions;
  return x.exact() < y.exact();
}

// x in the half-open arc [low, high), counter-clockwise.
bool in_half_open(const Angle_sum& low, const Angle_sum& x, const Angle_sum& high, std::size_t& exact_decisions) {
  const double to_x = normalized(x.radians() - low.radians());
  const double to_high = normalized(high.radians() - low.radians());
  if (!near_wrap(to_x) && !near_wrap(to_high) && std::abs(to_x - to_high) > numeric_doubt) return to_x < to_high;
  ++exact_decisions;
  const Direction l = low.exact(), v = x.exact(), h = high.exact();
  return v == l || (l != h && Direction::is_strictly_between(l, v, h));
}

struct Node {
  Arc_state state;
  long parent;  // index of the next fence's node, -1 for the last fence
};

class Backward_search {
 public:
  Backward_search(const Search_problem& problem, double threshold_degrees)
      : problem_(problem), push_(*problem.push), belt_(*problem.belt), n_(push_.size()), threshold_degrees_(threshold_degrees) {
    threshold_.exact = Direction::from_degrees(Rational(threshold_degrees));
    threshold_.radians = threshold_degrees * M_PI / 180.0;
    for (const auto& s : push_.stable_orientations()) {
      stable_.push_back({s.contact_normal, s.contact_normal.radians()});
      maximum_.push_back({s.basin.begin(), s.basin.begin().radians()});
    }
    for (const auto& w : belt_.walls) {
      walls_.push_back({{w.psi_low, w.psi_low.radians()}, {w.psi_high, w.psi_high.radians()}, {w.exit, w.exit.radians()}});
      wall_usable_.push_back(belt_.push_plan || wider_than_twice_threshold(walls_.back().psi_low, walls_.back().psi_high));
    }
    compute_margin_runs(threshold_degrees);
  }

  Search_outcome run() {
    Search_outcome outcome;
    const std::size_t wall_count = walls_.size();
    cover_.assign(wall_count, std::vector<std::size_t>(n_, 0));

    std::vector<std::size_t> layer;
    for (std::size_t j : problem_.final_basins)
      for (std::size_t w = 0; w < wall_count; ++w)
        if (wall_usable_[w] && run_[w][j] >= 1) {
          if (is_goal({w, j, 1})) return finish(outcome, add_node({{w, j, 1}, -1}), 1);
          layer.push_back(add_node({{w, j, 1}, -1}));
          cover_[w][j] = 1;
        }

    for (std::size_t depth = 1; !layer.empty(); ++depth) {
      outcome.layers = depth;
      if (depth >= problem_.max_fences) {
        outcome.limit_reached = true;
        outcome.limit_message = "the fence search reached its depth limit of " + std::to_string(problem_.max_fences) +
                                " fences without a design";
        return outcome;
      }
      // Best (longest) predecessor arc per (wall, start) among this layer's targets.
      std::vector<std::vector<std::size_t>> best_length(wall_count, std::vector<std::size_t>(n_, 0));
      std::vector<std::vector<long>> best_parent(wall_count, std::vector<long>(n_, -1));
      for (std::size_t target : layer) {
        ++outcome.states_expanded;
        if (nodes_.size() > problem_.max_states) {
          outcome.limit_reached = true;
          outcome.limit_message = "the fence search reached its limit of " + std::to_string(problem_.max_states) + " states";
          return outcome;
        }
        expand(target, best_length, best_parent);
      }
      std::vector<std::size_t> next_layer;
      for (std::size_t w = 0; w < wall_count; ++w)
        for (std::size_t a = 0; a < n_; ++a) {
          const std::size_t length = best_length[w][a];
          if (length == 0) continue;
          const Arc_state state{w, a, length};
          if (is_goal(state)) return finish(outcome, add_node({state, best_parent[w][a]}), depth + 1);
        }
      for (std::size_t w = 0; w < wall_count; ++w) {
        const std::vector<std::size_t> old_reach = reach_prefix_max(cover_[w]);
        const std::vector<std::size_t> new_reach = reach_prefix_max(best_length[w]);
        for (std::size_t a = 0; a < n_; ++a) {
          const std::size_t length = best_length[w][a];
          if (length == 0) continue;
          const std::size_t end = a + n_ + length;
          // Dominated: an arc of an earlier layer, or another of this layer,
          // on the same wall contains it. Its predecessors are theirs.
          if (old_reach[a + n_] >= end || (a + n_ >= 1 && new_reach[a + n_ - 1] >= end)) continue;
          next_layer.push_back(add_node({{w, a, length}, best_parent[w][a]}));
        }
        for (std::size_t a = 0; a < n_; ++a) cover_[w][a] = std::max(cover_[w][a], best_length[w][a]);
      }
      layer = std::move(next_layer);
    }
    outcome.exact_decisions = exact_decisions_;
    return outcome;  // every state explored: no design at this threshold
  }

 private:
  struct Wall_angles {
    Base_angle psi_low, psi_high, exit;
  };

  bool less(const Angle_sum& x, const Angle_sum& y) { return angle_less(x, y, exact_decisions_); }
  bool within(const Angle_sum& low, const Angle_sum& x, const Angle_sum& high) {
    return in_half_open(low, x, high, exact_decisions_);
  }

  bool wider_than_twice_threshold(const Base_angle& low, const Base_angle& high) {
    if (threshold_degrees_ <= 0) return true;  // walls are open arcs of positive width
    Angle_sum twice, width;
    twice.plus(threshold_).plus(threshold_);
    width.plus(high).minus(low);
    return less(twice, width);
  }

  // run_[w][a]: how many consecutive stable edges from a have a margin above
  // the threshold on the side wall w's tail turns them toward.
  void compute_margin_runs(double threshold_degrees) {
    run_.assign(walls_.size(), std::vector<std::size_t>(n_, 0));
    all_edges_allowed_.assign(walls_.size(), true);
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      std::vector<char> allowed(n_, 1);
      if (!belt_.push_plan)
        for (std::size_t j = 0; j < n_; ++j) allowed[j] = margin_above(j, belt_.walls[w].tail_turns_ccw, threshold_degrees);
      all_edges_allowed_[w] = std::all_of(allowed.begin(), allowed.end(), [](char c) { return c != 0; });
      for (std::size_t step = 2 * n_; step-- > 0;) {
        const std::size_t a = step % n_;
        if (!allowed[a]) {
          run_[w][a] = 0;
        } else {
          run_[w][a] = std::min(n_, 1 + run_[w][(a + 1) % n_]);
        }
      }
    }
  }

  bool margin_above(std::size_t j, bool ccw_side, double threshold_degrees) {
    if (threshold_degrees <= 0) return true;
    if (n_ == 1) return true;  // one basin: the part cannot change edge
    Angle_sum margin, threshold;
    threshold.plus(threshold_);
    if (ccw_side)
      margin.plus(maximum_[(j + 1) % n_]).minus(stable_[j]);
    else
      margin.plus(stable_[j]).minus(maximum_[j]);
    return less(threshold, margin);
  }

  bool is_goal(const Arc_state& s) const {
    return s.length >= problem_.period_basins && all_edges_allowed_[s.wall_slot];
  }

  std::size_t add_node(const Node& node) {
    nodes_.push_back(node);
    return nodes_.size() - 1;
  }

  Search_outcome& finish(Search_outcome& outcome, std::size_t goal, std::size_t depth) {
    outcome.exact_decisions = exact_decisions_;
    outcome.found = true;
    outcome.layers = depth;
    for (long i = static_cast<long>(goal); i >= 0; i = nodes_[static_cast<std::size_t>(i)].parent)
      outcome.fences.push_back(nodes_[static_cast<std::size_t>(i)].state);
    return outcome;
  }

  // For the doubled index p in [0, 2n): the largest end p + cover[p mod n]
  // over positions up to p (0 where no arc starts).
  std::vector<std::size_t> reach_prefix_max(const std::vector<std::size_t>& cover) const {
    std::vector<std::size_t> prefix(2 * n_, 0);
    std::size_t best = 0;
    for (std::size_t p = 0; p < 2 * n_; ++p) {
      const std::size_t length = cover[p % n_];
      if (length > 0) best = std::max(best, p + length);
      prefix[p] = best;
    }
    return prefix;
  }

  void expand(std::size_t target_index, std::vector<std::vector<std::size_t>>& best_length,
              std::vector<std::vector<long>>& best_parent) {
    const Arc_state target = nodes_[target_index].state;
    const Base_angle& arc_begin = maximum_[target.start];
    const Base_angle& arc_end = maximum_[(target.start + target.length) % n_];
    // The arc shrunk by the threshold at both ends: (alpha, beta).
    Angle_sum alpha, beta, width;
    alpha.plus(arc_begin).plus(threshold_);
    beta.plus(arc_end).minus(threshold_);
    width.plus(arc_end).minus(arc_begin).minus(threshold_).minus(threshold_);
    if (threshold_degrees_ > 0 && target.length < n_) {
      Angle_sum twice, full;
      twice.plus(threshold_).plus(threshold_);
      full.plus(arc_end).minus(arc_begin);
      if (!less(twice, full)) return;  // narrower than 2q
    }
    const Wall_angles& next_wall = walls_[target.wall_slot];
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      if (!wall_usable_[w] || !wall_usable_[target.wall_slot]) continue;
      if (target.length == n_) {
        // Every arrival ends in the final orientation: any turn the walls
        // allow will do, so each start's longest allowed arc is a predecessor.
        for (std::size_t a = 0; a < n_; ++a)
          if (run_[w][a] > best_length[w][a]) {
            best_length[w][a] = std::min(n_, run_[w][a]);
            best_parent[w][a] = static_cast<long>(target_index);
          }
        continue;
      }
      // If the image s_a..s_b fits, so does s_(a+1)..s_b: the last image
      // point that fits never moves back as the start advances, so one sweep
      // of two pointers finds every start's longest image.
      std::size_t end = 0;  // one past the longest fitting image's last index, unwrapped
      for (std::size_t a = 0; a < n_; ++a) {
        end = std::max(end, a);
        // Turns t admissible for the next wall, as positions u = s_a + t of
        // the image's first point: (v_low, v_high).
        Angle_sum v_low, v_high;
        if (!belt_.push_plan) {
          v_low.plus(stable_[a]).plus(next_wall.psi_low).minus(walls_[w].exit).plus(threshold_);
          v_high.plus(stable_[a]).plus(next_wall.psi_high).minus(walls_[w].exit).minus(threshold_);
        }
        auto fits = [&](std::size_t length) {
          const Base_angle& last = stable_[(a + length - 1) % n_];
          if (length > 1) {  // a single point's image has width 0, below any target's
            Angle_sum image_width;
            image_width.plus(last).minus(stable_[a]);
            if (!less(image_width, width)) return false;
          }
          if (belt_.push_plan) return true;
          // u ranges over (alpha, gamma): the image fits inside the shrunk arc.
          Angle_sum gamma;
          gamma.plus(arc_end).minus(threshold_).minus(last).plus(stable_[a]);
          return within(v_low, alpha, v_high) || within(alpha, v_low, gamma);
        };
        while (end < a + n_ && fits(end - a + 1)) ++end;
        const std::size_t good = std::min(end - a, run_[w][a]);
        if (good == 0) continue;
        if (good > best_length[w][a]) {
          best_length[w][a] = good;
          best_parent[w][a] = static_cast<long>(target_index);
        }
      }
    }
  }

  const Search_problem& problem_;
  const Push_function& push_;
  const Belt_model& belt_;
  const std::size_t n_;
  const double threshold_degrees_;
  Base_angle threshold_;
  std::vector<Base_angle> stable_;
  std::vector<Base_angle> maximum_;
  std::vector<Wall_angles> walls_;
  std::vector<bool> wall_usable_;
  std::vector<std::vector<std::size_t>> run_;
  std::vector<bool> all_edges_allowed_;
  std::vector<std::vector<std::size_t>> cover_;
  std::vector<Node> nodes_;
  std::size_t exact_decisions_ = 0;
};

}  // namespace

Search_outcome search_fences(const Search_problem& problem, double threshold_degrees) {
  return Backward_search(problem, threshold_degrees).run();
}

}  // namespace partfeed::fence_detail
