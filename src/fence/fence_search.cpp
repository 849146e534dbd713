#include "fence/fence_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#if defined(__GNUC__) || defined(__clang__)
#define PARTFEED_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#define PARTFEED_NOINLINE __declspec(noinline)
#else
#define PARTFEED_NOINLINE
#endif

namespace partfeed::fence_detail {

struct Base_angle {
  Direction exact;
  double radians = 0;  // in [0, 2 pi)
};

namespace {

constexpr double two_pi = 2 * M_PI;
// Decisions closer than this (radians) to a tie are taken exactly; farther
// ones are safe in doubles, whose error here is below 1e-13.
constexpr double numeric_doubt = 1e-9;
constexpr double infinity = std::numeric_limits<double>::infinity();

// An angle given within a few turns of [0, 2 pi), reduced into [0, 2 pi] by
// whole turns (std::fmod costs far more). A tiny negative value can round up
// to 2 pi itself; the callers' values are continuous across the wrap.
double normalized(double radians) {
  while (radians >= two_pi) radians -= two_pi;
  while (radians < 0) radians += two_pi;
  return radians;
}

// The counter-clockwise angle from `from` to `to`, in [0, 2 pi], accurate
// also near both ends: there the difference of the two angles in doubles
// cannot tell a tiny angle from almost a full turn, nor can a single
// radians() of the exact difference (it rounds 2 pi down to 0).
double ccw_radians(const Base_angle& from_angle, const Base_angle& to_angle) {
  const double fast = normalized(to_angle.radians - from_angle.radians);
  if (fast > 1e-6 && fast < two_pi - 1e-6) return fast;
  const Direction& from = from_angle.exact;
  const Direction& to = to_angle.exact;
  if (from == to) return 0;
  const double forward = (to - from).radians(), backward = (from - to).radians();
  if (forward == 0 && backward == 0) return Direction::is_strictly_between(from, to, from.opposite()) ? 0.0 : two_pi;
  if (forward == 0) return two_pi - backward;
  if (backward == 0) return forward;
  return forward <= M_PI ? forward : two_pi - backward;
}

// x in the half-open arc [low, high), counter-clockwise, exactly.
bool in_half_open_exact(const Direction& low, const Direction& x, const Direction& high) {
  return x == low || (low != high && Direction::is_strictly_between(low, x, high));
}

}  // namespace

struct Wall_angles {
  Base_angle psi_low, psi_high, exit;
  double width = 0;  // counter-clockwise from psi_low to psi_high, radians
};

struct Angle_tables {
  std::size_t n = 0;
  bool push_plan = false;
  std::vector<Base_angle> stable;   // contact normals
  std::vector<Base_angle> maximum;  // basin begins
  // Unwrapped radians, so that the search's widths and margins are plain
  // differences: s[i] the contact normal of basin i mod n, increasing, and
  // m[i] the begin of that basin, m[i] < s[i] < m[i + 1]; s[i + n] = s[i] +
  // 2 pi, m[i + n] = m[i] + 2 pi.
  std::vector<double> s;  // 2n entries
  std::vector<double> m;  // 2n + 1 entries
  std::vector<Wall_angles> walls;
};

std::shared_ptr<const Angle_tables> make_angle_tables(const Push_function& push, const Belt_model& belt) {
  auto tables = std::make_shared<Angle_tables>();
  Angle_tables& t = *tables;
  const std::size_t n = push.size();
  t.n = n;
  t.push_plan = belt.push_plan;
  for (const auto& s : push.stable_orientations()) {
    t.stable.push_back({s.contact_normal, s.contact_normal.radians()});
    t.maximum.push_back({s.basin.begin(), s.basin.begin().radians()});
  }
  t.s.assign(2 * n, 0.0);
  t.m.assign(2 * n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double s = t.stable[i].radians;
    // Sorted by exact angle in [0, 2 pi), but a normal just below 2 pi
    // rounds to 0: it is the one below the x axis with a value under pi.
    // (Comparing with the previous value fails when that one is pi itself.)
    if (s < M_PI && Direction::is_strictly_between(Direction(-1, 0), t.stable[i].exact, Direction(1, 0))) s += two_pi;
    t.s[i] = s;
    t.m[i] = s - ccw_radians(t.maximum[i], t.stable[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    t.s[i + n] = t.s[i] + two_pi;
    t.m[i + n] = t.m[i] + two_pi;
  }
  t.m[2 * n] = t.m[0] + 2 * two_pi;
  for (const auto& w : belt.walls) {
    Wall_angles angles{{w.psi_low, w.psi_low.radians()}, {w.psi_high, w.psi_high.radians()}, {w.exit, w.exit.radians()}, 0.0};
    angles.width = belt.push_plan ? two_pi : ccw_radians(angles.psi_low, angles.psi_high);
    t.walls.push_back(std::move(angles));
  }
  return tables;
}

namespace {

struct Node {
  Arc_state state;
  long parent;  // index of the next fence's node, -1 for the last fence
};

class Backward_search {
 public:
  Backward_search(const Search_problem& problem, const Angle_tables& tables, double threshold_degrees)
      : problem_(problem),
        t_(tables),
        n_(tables.n),
        threshold_degrees_(threshold_degrees),
        q_(threshold_degrees * M_PI / 180.0) {
    for (std::size_t w = 0; w < t_.walls.size(); ++w) wall_usable_.push_back(t_.push_plan || wider_than_twice_threshold(w));
    compute_margin_runs();
  }

  Search_outcome run() {
    Search_outcome outcome;
    const std::size_t wall_count = t_.walls.size();
    cover_.assign(wall_count, std::vector<std::size_t>(n_, 0));

    std::vector<std::size_t> layer, next_layer;
    std::vector<std::vector<std::size_t>> best_length;
    std::vector<std::vector<long>> best_parent;
    std::vector<std::size_t> old_reach, new_reach;
    for (std::size_t j : problem_.final_basins)
      for (std::size_t w = 0; w < wall_count; ++w) {
        if (!wall_usable_[w]) continue;
        if (run_[w][j] == 0) {
          note_failed(failed_margin_[w][j]);
          continue;
        }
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
        return close(outcome);
      }
      // Best (longest) predecessor arc per (wall, start) among this layer's targets.
      best_length.assign(wall_count, std::vector<std::size_t>(n_, 0));
      best_parent.assign(wall_count, std::vector<long>(n_, -1));
      for (std::size_t target : layer) {
        ++outcome.states_expanded;
        if (nodes_.size() > problem_.max_states) {
          outcome.limit_reached = true;
          outcome.limit_message = "the fence search reached its limit of " + std::to_string(problem_.max_states) + " states";
          return close(outcome);
        }
        expand(target, best_length, best_parent);
      }
      next_layer.clear();
      for (std::size_t w = 0; w < wall_count; ++w)
        for (std::size_t a = 0; a < n_; ++a) {
          const std::size_t length = best_length[w][a];
          if (length == 0) continue;
          const Arc_state state{w, a, length};
          if (is_goal(state)) return finish(outcome, add_node({state, best_parent[w][a]}), depth + 1);
        }
      for (std::size_t w = 0; w < wall_count; ++w) {
        reach_prefix_max(cover_[w], old_reach);
        reach_prefix_max(best_length[w], new_reach);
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
      layer.swap(next_layer);
    }
    return close(outcome);  // every state explored: no design at this threshold
  }

 private:
  // value > q, for a tolerance or margin computed in doubles (radians, to
  // within 1e-13); a close call is decided by `exact`. When the answer is
  // no, `failed` receives the value (q itself after an exact decision).
  template <class Exact>
  bool exceeds_threshold(double value, Exact&& exact, double& failed) {
    if (value > q_ + numeric_doubt) return true;
    if (value < q_ - numeric_doubt) {
      failed = value;
      return false;
    }
    ++exact_decisions_;
    if (exact()) return true;
    failed = q_;
    return false;
  }

  // A test against the threshold came out "no" and decided something.
  void note_failed(double value) { largest_failed_ = std::max(largest_failed_, value); }

  const Direction& exact_threshold() {
    if (!threshold_exact_) threshold_exact_ = Direction::from_degrees(Rational(threshold_degrees_));
    return *threshold_exact_;
  }

  bool wider_than_twice_threshold(std::size_t w) {
    if (threshold_degrees_ <= 0) return true;  // walls are open arcs of positive width
    const Wall_angles& wall = t_.walls[w];
    double failed = 0;
    const bool wide = exceeds_threshold(
        0.5 * wall.width,
        [&] {
          const Direction& q = exact_threshold();
          return q + q < wall.psi_high.exact - wall.psi_low.exact;
        },
        failed);
    if (!wide) note_failed(failed);
    return wide;
  }

  // run_[w][a]: how many consecutive stable edges from a have a margin above
  // the threshold on the side wall w's tail turns them toward. The margins
  // found not above it are kept, to be noted where they decide something.
  void compute_margin_runs() {
    const std::size_t wall_count = t_.walls.size();
    run_.assign(wall_count, std::vector<std::size_t>(n_, 0));
    failed_margin_.assign(wall_count, std::vector<double>(n_, -infinity));
    smallest_failed_margin_.assign(wall_count, infinity);
    largest_failed_margin_.assign(wall_count, -infinity);
    all_edges_allowed_.assign(wall_count, true);
    for (std::size_t w = 0; w < wall_count; ++w) {
      std::vector<char> allowed(n_, 1);
      if (!t_.push_plan)
        for (std::size_t j = 0; j < n_; ++j) {
          double failed = 0;
          allowed[j] = margin_above(j, problem_.belt->walls[w].tail_turns_ccw, failed);
          if (!allowed[j]) {
            failed_margin_[w][j] = failed;
            smallest_failed_margin_[w] = std::min(smallest_failed_margin_[w], failed);
            largest_failed_margin_[w] = std::max(largest_failed_margin_[w], failed);
          }
        }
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

  bool margin_above(std::size_t j, bool ccw_side, double& failed) {
    if (threshold_degrees_ <= 0) return true;
    if (n_ == 1) return true;  // one basin: the part cannot change edge
    const double margin = ccw_side ? t_.m[j + 1] - t_.s[j] : t_.s[j] - t_.m[j];
    return exceeds_threshold(
        margin,
        [&] {
          const Direction exact_margin = ccw_side ? t_.maximum[(j + 1) % n_].exact - t_.stable[j].exact
                                                  : t_.stable[j].exact - t_.maximum[j].exact;
          return exact_threshold() < exact_margin;
        },
        failed);
  }

  bool is_goal(const Arc_state& s) {
    if (s.length < problem_.period_basins) return false;
    if (all_edges_allowed_[s.wall_slot]) return true;
    // Not a goal while any edge's margin stays at most the threshold.
    note_failed(smallest_failed_margin_[s.wall_slot]);
    return false;
  }

  std::size_t add_node(const Node& node) {
    nodes_.push_back(node);
    return nodes_.size() - 1;
  }

  Search_outcome& close(Search_outcome& outcome) {
    outcome.exact_decisions = exact_decisions_;
    outcome.largest_failed_value_degrees = largest_failed_ * (180.0 / M_PI);
    return outcome;
  }

  Search_outcome& finish(Search_outcome& outcome, std::size_t goal, std::size_t depth) {
    outcome.found = true;
    outcome.layers = depth;
    for (long i = static_cast<long>(goal); i >= 0; i = nodes_[static_cast<std::size_t>(i)].parent)
      outcome.fences.push_back(nodes_[static_cast<std::size_t>(i)].state);
    return close(outcome);
  }

  // For the doubled index p in [0, 2n): the largest end p + cover[p mod n]
  // over positions up to p (0 where no arc starts).
  void reach_prefix_max(const std::vector<std::size_t>& cover, std::vector<std::size_t>& prefix) const {
    prefix.assign(2 * n_, 0);
    std::size_t best = 0;
    for (std::size_t p = 0; p < 2 * n_; ++p) {
      const std::size_t length = cover[p % n_];
      if (length > 0) best = std::max(best, p + length);
      prefix[p] = best;
    }
  }

  // The exact form of the fit test (a close call): the image
  // s_a .. s_(a + length - 1) of a predecessor on wall w, turned by some t
  // that the target's wall allows (psi = e_w + t, shrunk by q at both ends),
  // lies inside the target arc shrunk by q at both ends.
  bool fits_exact(const Arc_state& target, std::size_t w, std::size_t a, std::size_t length) {
    const Direction& q = exact_threshold();
    const Direction& arc_begin = t_.maximum[target.start].exact;
    const Direction& arc_end = t_.maximum[(target.start + target.length) % n_].exact;
    const Direction& first = t_.stable[a].exact;
    const Direction& last = t_.stable[(a + length - 1) % n_].exact;
    if (length > 1) {  // a single point's image has width 0, below any target's
      if (!(last - first < arc_end - arc_begin - q - q)) return false;
    }
    if (t_.push_plan) return true;
    const Wall_angles& next_wall = t_.walls[target.wall_slot];
    const Direction& exit = t_.walls[w].exit.exact;
    // u = s_a + t ranges over (alpha, gamma): the image fits inside the
    // shrunk arc; and over (v_low, v_high): the wall allows the turn.
    const Direction alpha = arc_begin + q;
    const Direction gamma = arc_end - q - last + first;
    const Direction v_low = first + next_wall.psi_low.exact - exit + q;
    const Direction v_high = first + next_wall.psi_high.exact - exit - q;
    return in_half_open_exact(v_low, alpha, v_high) || in_half_open_exact(alpha, v_low, gamma);
  }

  void expand(std::size_t target_index, std::vector<std::vector<std::size_t>>& best_length,
              std::vector<std::vector<long>>& best_parent) {
    const Arc_state target = nodes_[target_index].state;
    const std::size_t wall_count = t_.walls.size();
    if (!wall_usable_[target.wall_slot]) return;
    if (target.length == n_) {
      // Every arrival ends in the final orientation: any turn the walls
      // allow will do, so each start's longest allowed arc is a predecessor.
      for (std::size_t w = 0; w < wall_count; ++w) {
        if (!wall_usable_[w]) continue;
        note_failed(largest_failed_margin_[w]);  // every run counts here
        for (std::size_t a = 0; a < n_; ++a)
          if (run_[w][a] > best_length[w][a]) {
            best_length[w][a] = std::min(n_, run_[w][a]);
            best_parent[w][a] = static_cast<long>(target_index);
          }
      }
      return;
    }
    const std::size_t c = target.start;
    // The arc [m_c, m_(c + length)): its width, and half of it is the
    // largest tolerance any fence into it can have.
    const double arc_width = t_.m[c + target.length] - t_.m[c];
    if (threshold_degrees_ > 0) {
      double failed = 0;
      const bool wide = exceeds_threshold(
          0.5 * arc_width,
          [&] {
            const Direction& q = exact_threshold();
            return q + q < t_.maximum[(c + target.length) % n_].exact - t_.maximum[c].exact;
          },
          failed);
      if (!wide) {  // narrower than 2q
        note_failed(failed);
        return;
      }
    }
    for (std::size_t w = 0; w < wall_count; ++w) {
      if (!wall_usable_[w]) continue;
      if (t_.push_plan)
        sweep<true>(target, target_index, w, arc_width, best_length[w], best_parent[w]);
      else
        sweep<false>(target, target_index, w, arc_width, best_length[w], best_parent[w]);
    }
  }

  // For every start a, the longest image s_a .. s_b of an arc on wall w that
  // fits into the target (as in fits_exact), when it is longer than `best`.
  //
  // A fence on the target's wall, after one on wall w, has psi = e_w + t with
  // t in D = (psi_low - e_w, psi_high - e_w), and t moves the image into the
  // arc for t in J = (m_c - s_a, m_(c + length) - s_b), of width `inside` =
  // |arc| - (s_b - s_a). The widest piece of their intersection (of psi: the
  // fence's admissible interval) is twice the fence's tolerance. With
  // x = (m_c - s_a) - (psi_low - e_w) mod 2 pi, where J starts after D,
  // that width is
  //   F = max(min(inside, |D| - x), min(|D|, inside + x - 2 pi))
  // (negative: a gap), continuous in x also where x wraps around. It fits
  // when F > 2q. A push plan allows any turn: F = inside (x = 0, |D| = 2 pi).
  template <bool push_plan>
  void sweep(const Arc_state& target, std::size_t target_index, std::size_t w, double arc_width,
             std::vector<std::size_t>& best, std::vector<long>& best_parent) {
    const double* s = t_.s.data();
    const std::size_t* run = run_[w].data();
    const double wall_width = push_plan ? two_pi : t_.walls[target.wall_slot].width;
    const double base =
        push_plan ? 0.0 : normalized(t_.m[target.start] - (t_.walls[target.wall_slot].psi_low.radians - t_.walls[w].exit.radians));
    // Widths above `sure` fit, below `doubtful` do not, in between is a close call.
    const double sure = 2 * (q_ + numeric_doubt), doubtful = 2 * (q_ - numeric_doubt);
    // If the image s_a..s_b fits, so does s_(a+1)..s_b (J only grows): the
    // last image point that fits never moves back as the start advances, so
    // one sweep of two pointers finds every start's longest image.
    std::size_t end = 0;       // one past the longest image known to fit, unwrapped
    double failed = -infinity;  // the largest value found not above q that decided something
    for (std::size_t a = 0; a < n_; ++a) {
      const std::size_t cap = run[a];  // at most n
      if (cap <= best[a]) {            // no improvement unless a margin changes
        if (cap < n_) failed = std::max(failed, failed_margin_[w][(a + cap) % n_]);
        continue;
      }
      const double first = s[a];
      double x = 0;
      if (!push_plan) {
        x = base - first;
        if (x < 0) x += two_pi;
      }
      const double after_wall = wall_width - x, wrapped = x - two_pi;
      // Does the image a..b fit?
      auto fits = [&](std::size_t b) {
        const double inside = arc_width - (s[b] - first);
        const double width = std::max(std::min(inside, after_wall), std::min(wall_width, inside + wrapped));
        if (width > sure) return true;
        if (width >= doubtful && close_call_fits(target, w, a, b - a + 1)) return true;
        failed = std::max(failed, width < doubtful ? 0.5 * width : q_);
        return false;
      };
      end = std::max(end, a);
      if (end - a <= best[a]) {  // an improvement needs one more than best
        if (!fits(a + best[a])) continue;
        end = a + best[a] + 1;
      }
      while (end < a + cap && fits(end)) ++end;
      const std::size_t good = std::min(end - a, cap);
      if (good == cap && cap < n_) failed = std::max(failed, failed_margin_[w][(a + cap) % n_]);
      if (good > best[a]) {
        best[a] = good;
        best_parent[a] = static_cast<long>(target_index);
      }
    }
    note_failed(failed);
  }

  // The fit test near a tie, exactly (out of line: the sweep stays small).
  PARTFEED_NOINLINE bool close_call_fits(const Arc_state& target, std::size_t w, std::size_t a, std::size_t length) {
    ++exact_decisions_;
    return fits_exact(target, w, a, length);
  }

  const Search_problem& problem_;
  const Angle_tables& t_;
  const std::size_t n_;
  const double threshold_degrees_;
  const double q_;  // radians
  std::optional<Direction> threshold_exact_;  // made for the first close call
  std::vector<bool> wall_usable_;
  std::vector<std::vector<std::size_t>> run_;
  std::vector<std::vector<double>> failed_margin_;  // -infinity where the margin is above q
  std::vector<double> smallest_failed_margin_, largest_failed_margin_;
  std::vector<bool> all_edges_allowed_;
  std::vector<std::vector<std::size_t>> cover_;
  std::vector<Node> nodes_;
  std::size_t exact_decisions_ = 0;
  double largest_failed_ = -infinity;
};

}  // namespace

double path_quality_degrees(const Search_problem& problem, const std::vector<Arc_state>& path) {
  std::shared_ptr<const Angle_tables> angles = problem.angles;
  if (!angles) angles = make_angle_tables(*problem.push, *problem.belt);
  const Angle_tables& t = *angles;
  const std::size_t n = t.n;
  double quality = infinity;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Arc_state& current = path[i];
    // The fence's admissible interval: its wall's range (a push plan's
    // first push: the whole circle), narrowed after the first fence by the
    // turns that carry the previous image into the arc (see sweep).
    double width = t.push_plan ? two_pi : t.walls[current.wall_slot].width;
    if (i > 0 && current.length < n) {
      const Arc_state& previous = path[i - 1];
      const std::size_t a = previous.start, b = previous.start + previous.length - 1;
      const std::size_t c = current.start;
      const double inside = (t.m[c + current.length] - t.m[c]) - (t.s[b] - t.s[a]);
      if (t.push_plan) {
        width = inside;
      } else {
        const double x = normalized(t.m[c] - (t.walls[current.wall_slot].psi_low.radians -
                                              t.walls[previous.wall_slot].exit.radians) - t.s[a]);
        width = std::max(std::min(inside, width - x), std::min(width, inside + x - two_pi));
      }
    }
    quality = std::min(quality, 0.5 * width);
    if (t.push_plan || n == 1) continue;
    const bool ccw = problem.belt->walls[current.wall_slot].tail_turns_ccw;
    const std::size_t count = i == 0 ? n : current.length;
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t j = (current.start + k) % n;
      quality = std::min(quality, ccw ? t.m[j + 1] - t.s[j] : t.s[j] - t.m[j]);
    }
  }
  return quality * (180.0 / M_PI);
}

Search_outcome search_fences(const Search_problem& problem, double threshold_degrees) {
  std::shared_ptr<const Angle_tables> angles = problem.angles;
  if (!angles) angles = make_angle_tables(*problem.push, *problem.belt);
  return Backward_search(problem, *angles, threshold_degrees).run();
}

}  // namespace partfeed::fence_detail
