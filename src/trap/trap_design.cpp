// The choice of a guillotine trap on F_safe (MODEL.md section 4): every
// allowed shift s = 90 deg - phi is searched, not only those that put the
// preferred orientation on a maximum of F_safe (the seed's incomplete rule),
// by branch and bound on the preferred orientation's lead over all others.
// phi is then set in the middle of the range over which a cut of the width
// in the middle of that lead provably feeds, and the width in the middle of
// its range there; the brute-force check confirms the result.

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/part_reach.h"
#include "partfeed/errors.h"
#include "partfeed/guillotine_trap.h"
#include "trap/orientation_on_track.h"
#include "trap/part_frame.h"

namespace partfeed {

namespace {

constexpr double pi = 3.14159265358979323846264338327950;
constexpr double degree = pi / 180;
// Leads below this fraction of the part's diameter are ties: below what the
// brute-force check resolves, and of no use in a workshop.
constexpr double lead_resolution = 1e-6;
// Leads closer than this fraction of the part's radius are equal to the
// evaluation's rounding (1e-12 of the size on compact parts).
constexpr double rounding_tie = 1e-9;
// Direct evaluations of F_safe after which the search over shifts stops
// halving intervals for one orientation and settles for what it has found
// (the grid scan and the refinement of the best candidates come on top).
constexpr std::size_t max_search_evaluations = 4000;
constexpr int refinement_candidates = 4;
// Longest part, relative to its width, whose safe widths doubles resolve
// with room for the search's and the check's tolerances.
constexpr double max_aspect_ratio = 1e6;
// The center of mass on an edge's line or at least this far (of the
// diameter) from it: the check's outline in doubles keeps it on its side.
constexpr double min_line_distance = 1e-12;
// The part's reach from C, in its input units: beyond these, products of two
// lengths (cross products in the brute-force check) leave the range where
// doubles keep their precision.
constexpr double max_reach = 1e150, min_reach = 1e-140;
// The shift of largest lead only seeds the choice of phi, which is then set
// at the middle of its feeding range: a few thousandths of a degree will do.
constexpr int golden_iterations = 12;
// Ends of the feeding ranges, in degrees (reported to three decimals).
constexpr double range_end_precision = 1e-4;
// Room for rounding in bounds from values at nearby shifts, of the radius.
constexpr double rounding_room = 1e-9;


// F_safe(alpha_j + s) for every j, from a table (`interpolate`) or directly.
struct Shift_values {
  double preferred = 0;
  double strongest_other = 0;  // 0 when there is no other orientation
  // False when the evaluation stopped early: then lead() is only an upper
  // bound, and already no more than the level it was asked to beat.
  bool exact = true;
  double lead() const { return preferred - strongest_other; }
};

// The search over shifts s = 90 - phi for one preferred orientation. Every
// decision it takes rests on one fact: F_safe is Lipschitz with constant 2 r
// per radian (r the largest distance from C to the hull), because turning
// the part by t moves every support segment's reaches by at most r t, and
// the widest gap the reaches admit by at most twice that. Hence
// - the table's linear interpolation (step h) is within r h of F_safe
//   everywhere ("half the slack", slack = 2 r h);
// - on [a, b] (length d radians) F_safe lies within
//   [(F(a) + F(b)) / 2 - r d, (F(a) + F(b)) / 2 + r d];
// - a lead, the difference of two such functions, moves by at most 4 r per
//   radian.
class Shift_search {
 public:
  Shift_search(const Safe_function& safe, std::vector<double> alphas, std::size_t preferred, double radius)
      : safe_(safe),
        table_(safe.samples()),
        alphas_(std::move(alphas)),
        preferred_(preferred),
        radius_(radius),
        slack_(2 * radius * Safe_function::sample_step_degrees() * degree),
        memo_(alphas_.size()),
        asked_(alphas_.size()) {}

  double slack() const { return slack_; }

  // F_safe of orientation j at the shift, directly (memoised: the searches
  // come back to the same shifts).
  double value(std::size_t j, double shift) const {
    auto& known = memo_[j];
    const auto found = known.find(shift);
    if (found != known.end()) return found->second;
    ask(j, shift);
    return known[shift] = safe_(alphas_[j] + shift);
  }

  // The values the search has asked for, each counted once whether it was
  // evaluated or settled by known_bound: the budget, and so the design, do
  // not depend on which of the two answered.
  std::size_t evaluations() const { return evaluations_; }

  // The lead at the shift against every other orientation, by branch and
  // bound: in order of their tabled safe widths, stopping once no other can
  // reach the strongest found (the table is within half the slack), or once
  // the lead is down to `stop_at` (a search that only needs to know that it
  // is no better than that: the result is then an upper bound).
  Shift_values direct(double shift, double stop_at = -INFINITY) const {
    Shift_values v;
    v.preferred = value(preferred_, shift);
    for (const auto& [tabled, j] : others_by_table(shift)) {
      if (tabled + 0.5 * slack_ < v.strongest_other) break;
      if (v.lead() <= stop_at) {
        v.exact = false;
        break;
      }
      // Skipping one that cannot be the strongest changes neither the
      // strongest found so far nor, so, where the loop stops.
      if (known_bound(j, shift) < v.strongest_other) {
        ask(j, shift);
        continue;
      }
      v.strongest_other = std::max(v.strongest_other, value(j, shift));
    }
    return v;
  }

  Shift_values interpolated(double shift) const {
    Shift_values v;
    for (std::size_t j = 0; j < alphas_.size(); ++j) {
      const double w = from_table(alphas_[j] + shift);
      if (j == preferred_)
        v.preferred = w;
      else
        v.strongest_other = std::max(v.strongest_other, w);
    }
    return v;
  }

  // The shift in [low, high] with the largest direct lead by golden-section
  // search (the lead is continuous but not unimodal: the best shift of the
  // neighbourhood). Each new point only has to beat the one it is compared
  // with, so it stops at that one's lead and then loses outright (-inf):
  // the point kept inside is always one whose lead is exact, and a loser
  // only becomes an end of the bracket, whose value is not used again.
  double refine(double low, double high) const {
    const double ratio = 0.5 * (std::sqrt(5.0) - 1);
    auto challenger = [&](double shift, double rival) {
      const Shift_values v = direct(shift, rival);
      return v.exact ? v.lead() : -INFINITY;
    };
    double a = low, b = high;
    double c = b - ratio * (b - a), d = a + ratio * (b - a);
    double fc = direct(c).lead(), fd = challenger(d, fc);
    for (int i = 0; i < golden_iterations; ++i) {
      if (fc > fd) {
        b = d, d = c, fd = fc;
        c = b - ratio * (b - a), fc = challenger(c, fd);
      } else {
        a = c, c = d, fc = fd;
        d = a + ratio * (b - a), fd = challenger(d, fc);
      }
    }
    return fc > fd ? c : d;
  }

  // Whether the cut of `width` feeds at every shift in [a, b]: the preferred
  // orientation's safe width is at least `width` there and every other's is
  // below it, proved from the table where it has room to spare and from
  // direct values at a and b otherwise.
  bool feeds_throughout(double a, double b, double width) const {
    const double d = std::fabs(b - a) * degree;
    const double table_error = 0.5 * slack_;
    auto lower = [&](std::size_t j) {
      const double tabled = min_on_table(j, a, b) - table_error;
      if (tabled >= width) return tabled;
      return 0.5 * (value(j, a) + value(j, b)) - radius_ * d;
    };
    if (lower(preferred_) < width) return false;
    for (std::size_t j = 0; j < alphas_.size(); ++j) {
      if (j == preferred_ || max_on_table(j, a, b) + table_error < width) continue;
      if (0.5 * (value(j, a) + value(j, b)) + radius_ * d >= width) return false;
    }
    return true;
  }

  // From a shift where the cut feeds, the farthest shift toward `limit` up
  // to which it provably feeds throughout: walked in table steps, and the
  // first step that cannot be proved halved down to `range_end_precision`.
  // Conservative: where an orientation comes within rounding of the width,
  // the range stops there.
  double feeding_end(double shift, double width, double limit) const {
    const double step = Safe_function::sample_step_degrees() * (limit > shift ? 1 : -1);
    double at = shift;
    for (;;) {
      double next = at + step;
      if ((step > 0 && next > limit) || (step < 0 && next < limit)) next = limit;
      if (next == at) return at;
      if (!feeds_throughout(at, next, width)) return proved_prefix_end(at, next, width);
      at = next;
    }
  }

 private:
  // An upper bound on F_safe of orientation j at the shift from its values
  // at the nearest shifts evaluated on either side (the Lipschitz bound, with
  // room for rounding); infinity before any. The searches close in on a few
  // shifts, where it is far tighter than the table's.
  double known_bound(std::size_t j, double shift) const {
    const auto& known = memo_[j];
    double bound = INFINITY;
    auto after = known.lower_bound(shift);
    if (after != known.end()) bound = after->second + 2 * radius_ * (after->first - shift) * degree;
    if (after != known.begin()) {
      --after;
      bound = std::min(bound, after->second + 2 * radius_ * (shift - after->first) * degree);
    }
    return bound + rounding_room * radius_;
  }

  // [a, b] cannot be proved to feed as a whole: the end of the longest
  // prefix [a, c] that can, to within `range_end_precision`.
  double proved_prefix_end(double a, double b, double width) const {
    while (std::fabs(b - a) > range_end_precision) {
      const double middle = 0.5 * (a + b);
      if (!feeds_throughout(a, middle, width)) {
        b = middle;
        continue;
      }
      if (feeds_throughout(middle, b, width)) return b;
      a = middle;
    }
    return a;
  }

  std::vector<std::pair<double, std::size_t>> others_by_table(double shift) const {
    std::vector<std::pair<double, std::size_t>> by_table;
    by_table.reserve(alphas_.size());
    for (std::size_t j = 0; j < alphas_.size(); ++j)
      if (j != preferred_) by_table.push_back({from_table(alphas_[j] + shift), j});
    std::sort(by_table.begin(), by_table.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    return by_table;
  }

  double from_table(double alpha) const {
    const double step = Safe_function::sample_step_degrees();
    double u = std::fmod(alpha, 180.0) / step;
    if (u < 0) u += table_.size();
    const std::size_t i = static_cast<std::size_t>(u) % table_.size();
    const double f = u - std::floor(u);
    return table_[i] * (1 - f) + table_[(i + 1) % table_.size()] * f;
  }

  // The interpolated table of orientation j over shifts [a, b]: linear
  // between samples, so its extremes lie at a, b or a sample in between.
  template <typename Pick>
  double extreme_on_table(std::size_t j, double a, double b, Pick pick) const {
    const double step = Safe_function::sample_step_degrees();
    const double from = alphas_[j] + std::min(a, b), to = alphas_[j] + std::max(a, b);
    double result = pick(from_table(from), from_table(to));
    for (double sample = std::ceil(from / step) * step; sample < to; sample += step)
      result = pick(result, from_table(sample));
    return result;
  }
  double max_on_table(std::size_t j, double a, double b) const {
    return extreme_on_table(j, a, b, [](double x, double y) { return std::max(x, y); });
  }
  double min_on_table(std::size_t j, double a, double b) const {
    return extreme_on_table(j, a, b, [](double x, double y) { return std::min(x, y); });
  }

  const Safe_function& safe_;
  const std::vector<double>& table_;
  std::vector<double> alphas_;
  std::size_t preferred_;
  double radius_;
  double slack_;
  void ask(std::size_t j, double shift) const {
    if (asked_[j].insert(shift).second) ++evaluations_;
  }

  mutable std::vector<std::map<double, double>> memo_;  // per orientation: shift -> F_safe
  mutable std::vector<std::set<double>> asked_;         // per orientation: every shift asked for
  mutable std::size_t evaluations_ = 0;
};

std::string orientation_name(int index) { return "orientation " + std::to_string(index); }

// The hull's width: the least distance between two parallel lines enclosing
// it, attained with one line through a hull edge (rotating calipers).
double hull_width(const std::vector<std::array<double, 2>>& hull) {
  const std::size_t n = hull.size();
  double least = INFINITY;
  std::size_t far = 1;
  auto distance = [&](std::size_t i, std::size_t k) {
    const auto& a = hull[i];
    const auto& b = hull[(i + 1) % n];
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    return std::fabs(ex * (hull[k][1] - a[1]) - ey * (hull[k][0] - a[0])) / std::hypot(ex, ey);
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t steps = 0; steps < n && distance(i, (far + 1) % n) > distance(i, far); ++steps) far = (far + 1) % n;
    least = std::min(least, distance(i, far));
  }
  return least;
}

std::vector<Trap_orientation> describe_orientations(const Push_function& push) {
  std::vector<Trap_orientation> out;
  for (const auto& s : push.stable_orientations()) out.push_back(trap_detail::orientation_on_track(s));
  return out;
}

// Fills in the safe widths at `shift` and the independent check's verdicts.
void evaluate_design(const Part& part, const Push_function& push, const Safe_function& safe, double shift,
                     Trap_design& design) {
  const Trap_check check = check_guillotine_trap(part, push, design.trap.phi_degrees, design.trap.width);
  for (std::size_t j = 0; j < design.orientations.size(); ++j) {
    Trap_orientation& o = design.orientations[j];
    o.safe_width = safe(o.alpha_degrees + shift);
    o.passes = o.safe_width >= design.trap.width;
    o.physically_carried = check.orientations[j].physically_carried;
    o.sweep_width_lower = check.orientations[j].sweep_width_lower;
    o.sweep_width_upper = check.orientations[j].sweep_width_upper;
    if (o.index != design.preferred && o.physically_carried) design.physical_disagreements.push_back(o.index);
  }
  design.verified = check.feeds(design.preferred);
  for (std::size_t j = 0; j < design.orientations.size(); ++j)
    if (design.orientations[j].passes != check.orientations[j].passes) design.verified = false;
}

// The exact reasons for no trap, decided before any safe width is
// evaluated: nothing to reject, or a parallel twin that F_safe's period makes
// indistinguishable. Fills `design` and returns true when one applies.
bool no_trap_exactly(const Push_function& push, std::size_t p, Trap_design& design) {
  const auto& stable = push.stable_orientations();
  if (stable.size() == 1) {
    design.reason = No_trap_reason::single_orientation;
    design.message = "the part has a single stable orientation: every part already arrives in it, no trap is needed";
    return true;
  }
  for (std::size_t j = 0; j < stable.size(); ++j) {
    if (j != p && stable[j].contact_normal == stable[p].contact_normal.opposite()) {
      design.reason = No_trap_reason::parallel_stable_edges;
      design.parallel_to = stable[j].index;
      design.message = orientation_name(design.preferred) + " rests on an edge parallel to that of " +
                       orientation_name(stable[j].index) +
                       " (180 degrees apart): F_safe has period 180 degrees, so no guillotine trap can pass one "
                       "and drop the other";
      return true;
    }
  }
  return false;
}

// Safe widths are evaluated in doubles: a part far longer than it is wide
// has features that rounding at its length swamps, and neither the search
// nor the brute-force check could tell its orientations apart; nor can they
// work on a part whose size squared overflows or underflows.
void check_proportions(const Part& part, const std::vector<std::array<double, 2>>& hull) {
  core::require_reach(part, min_reach, max_reach,
                      "guillotine-trap design, which evaluates safe widths in double precision,");
  const double width = hull_width(hull);
  if (width * max_aspect_ratio >= part.diameter()) return;
  std::ostringstream out;
  out << "the part is " << part.diameter() / width << " times as long as it is wide; guillotine-trap design "
      << "evaluates safe widths in double precision and needs a ratio below " << max_aspect_ratio;
  throw Limit_exceeded(out.str());
}

// Nor can the brute-force check, whose outline is in doubles, tell on which
// side of an edge's line C lies when C lies within rounding of it but not on
// it: it rejected every design of a comb with C 1.3e-18 of its size inside
// its hull (such a part all but balances on that hull edge's end), and of a
// gear with C 1e-17 off its radial edges' lines, an internal error; and
// there F_safe grows with the square root of that distance. The distance is
// taken from the coordinates rounded once, each once (8 ms at 10^5 vertices;
// the exact differences from C, as the check takes them, cost some 20 ms
// more), and exactly where that is within its rounding of the limit.
// `points` close into a ring of edges; `edge_name(i)` names the edge from
// point i to the next.
template <class Edge_name>
void check_clear_of_lines(const Part& part, const std::vector<Rational_point>& points, const Edge_name& edge_name) {
  const double least = min_line_distance * part.diameter();
  const Rational_point& c = part.center_of_mass();
  const double cx = c.x.get_d(), cy = c.y.get_d();
  const std::size_t n = points.size();
  std::vector<std::array<double, 2>> rounded(n);
  for (std::size_t i = 0; i < n; ++i) rounded[i] = {points[i].x.get_d(), points[i].y.get_d()};
  for (std::size_t i = 0; i < n; ++i) {
    const Rational_point& p = points[i];
    const Rational_point& q = points[(i + 1) % n];
    const auto [px, py] = rounded[i];
    const auto [qx, qy] = rounded[(i + 1) % n];
    const double ax = px - cx, ay = py - cy, ex = qx - px, ey = qy - py, length = std::hypot(ex, ey);
    // (Each rounding moves a point by a few units in the last place of the
    // largest coordinate; the distance by that, and by that over the edge's
    // length times C's distance from its end.)
    const double largest = std::max({std::fabs(px), std::fabs(py), std::fabs(qx), std::fabs(qy), std::fabs(cx),
                                     std::fabs(cy)});
    const double rounding =
        16 * std::numeric_limits<double>::epsilon() * largest * (1 + std::hypot(ax, ay) / length);
    if (std::fabs(ey * ax - ex * ay) / length > least + rounding) continue;
    // (From the exact differences: a part far from the origin can have
    // coordinates beyond a double's range, never lengths: require_reach.)
    const Rational edge_x = q.x - p.x, edge_y = q.y - p.y;
    const Rational cross = edge_x * (c.y - p.y) - edge_y * (c.x - p.x);
    const double distance = std::fabs(cross.get_d()) / std::hypot(edge_x.get_d(), edge_y.get_d());
    if (sgn(cross) == 0 || distance >= least) continue;
    std::ostringstream out;
    out << "the center of mass lies " << distance / part.diameter() << " of the part's diameter from the line of "
        << edge_name(i) << " (" << p.x.get_str() << ", " << p.y.get_str() << ") to (" << q.x.get_str() << ", "
        << q.y.get_str() << "); guillotine-trap design evaluates safe widths in double precision, and its "
        << "brute-force check needs the center of mass on an edge's line or at least " << min_line_distance
        << " of the diameter from it";
    throw Limit_exceeded(out.str());
  }
}

void check_center_clear(const Part& part) {
  check_clear_of_lines(part, part.hull(), [](std::size_t) { return std::string("the convex hull's edge from"); });
  const std::vector<std::size_t>& input = part.input_indices();
  const std::size_t n = input.size();
  check_clear_of_lines(part, part.vertices(), [&](std::size_t i) {
    return "edge " + std::to_string(input[i]) + "-" + std::to_string(input[(i + 1) % n]) + " from";
  });
}

// The shifts s = 90 - phi that the options allow: [low, high], and the
// closed range [lowest, highest] the searches may use (phi = 0 and 180 are
// not cuts, so with open ends they stop 1e-6 degrees short, which the
// reports' six decimals show).
struct Allowed_shifts {
  double low = 0, high = 0, lowest = 0, highest = 0;
  bool gap_only = false;

  explicit Allowed_shifts(const Trap_options& options) : gap_only(options.gap_only) {
    if (gap_only) return;
    low = options.min_trap_angle_degrees - 90;
    high = 90 - options.min_trap_angle_degrees;
    const bool open_ends = options.min_trap_angle_degrees == 0;
    lowest = open_ends ? -90 + 1e-6 : low;
    highest = open_ends ? 90 - 1e-6 : high;
  }
};

struct Shift_scan {
  std::vector<std::pair<double, Shift_values>> ranked;  // the best few shifts, largest lead first
  bool budget_reached = false;
};

// The candidate shifts. On the grid of table steps the interpolated lead is
// within the slack of the true one, and between grid points the true lead
// moves by at most the slack more: an interval whose ends' interpolated
// leads are both below least_lead - 2 slack holds no trap. The others are
// examined directly, most promising first, halving while the Lipschitz bound
// leaves room for a lead above both least_lead and the best found by more
// than the slack (branch and bound on the largest lead, to within the slack:
// phi is centred in its range next, so the last fraction of lead is not
// worth the evaluations), to a depth of 1/64 of a step and within a budget
// of evaluations (a part whose orientations tie over long stretches would
// otherwise be halved everywhere).
Shift_scan scan_shifts(const Shift_search& search, const Allowed_shifts& allowed, double radius,
                       double least_lead) {
  Shift_scan scan;
  std::vector<std::pair<double, double>> found;  // (shift, direct lead)
  if (allowed.gap_only) {
    scan.ranked.push_back({0.0, search.direct(0)});
    return scan;
  }
  const double step = Safe_function::sample_step_degrees();
  const double slack = search.slack();
  std::vector<double> grid;
  for (double s = allowed.low; s <= allowed.high + 1e-12; s += step) grid.push_back(std::min(s, allowed.high));
  if (grid.back() < allowed.high) grid.push_back(allowed.high);
  grid.front() = allowed.lowest;
  grid.back() = allowed.highest;
  std::vector<double> interpolated;
  for (double shift : grid) interpolated.push_back(search.interpolated(shift).lead());
  double best_found = -INFINITY;
  // A shift's lead, or, once some shift feeds, an upper bound on it when it
  // is no better than the best found: enough for the bounds below, and such
  // a shift is never a candidate (so only exact leads are kept in `found`,
  // which ranks the candidates). Most shifts are such, and each other
  // orientation evaluated costs a sweep of the part. (Until a shift feeds,
  // leads are exact: they give the shortfall when none does.)
  auto lead_of = [&](double shift) {
    const Shift_values v = search.direct(shift, best_found > least_lead ? best_found : -INFINITY);
    if (v.exact) {
      found.push_back({shift, v.lead()});
      best_found = std::max(best_found, v.lead());
    }
    return v.lead();
  };
  auto worth = [&](double bound) { return bound > std::max(least_lead, best_found + slack); };
  // Most promising intervals first, so that a budget cut leaves the rest.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i + 1 < grid.size(); ++i)
    if (std::max(interpolated[i], interpolated[i + 1]) + 2 * slack > least_lead) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return std::max(interpolated[x], interpolated[x + 1]) > std::max(interpolated[y], interpolated[y + 1]);
  });
  std::function<void(double, double, double, double, int)> examine = [&](double a, double b, double la, double lb,
                                                                        int depth) {
    if (!worth(0.5 * (la + lb) + 2 * radius * std::fabs(b - a) * degree) || depth == 6) return;
    if (search.evaluations() > max_search_evaluations) {
      scan.budget_reached = true;
      return;
    }
    const double middle = 0.5 * (a + b);
    const double lm = lead_of(middle);
    examine(a, middle, la, lm, depth + 1);
    examine(middle, b, lm, lb, depth + 1);
  };
  for (std::size_t i : order) {
    if (!worth(std::max(interpolated[i], interpolated[i + 1]) + 2 * slack)) continue;
    const double la = lead_of(grid[i]), lb = lead_of(grid[i + 1]);
    examine(grid[i], grid[i + 1], la, lb, 0);
  }
  if (!(best_found > least_lead)) {
    // None feeds: the report gives the least shortfall, so the shifts whose
    // tabled leads are highest are evaluated too (and polished below).
    std::vector<std::size_t> by_table(grid.size());
    std::iota(by_table.begin(), by_table.end(), std::size_t{0});
    std::stable_sort(by_table.begin(), by_table.end(),
                     [&](std::size_t x, std::size_t y) { return interpolated[x] > interpolated[y]; });
    for (std::size_t k = 0; k < std::min<std::size_t>(by_table.size(), refinement_candidates); ++k)
      lead_of(grid[by_table[k]]);
  }
  // Polish the best few within the step around them.
  std::stable_sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.second > y.second; });
  const std::size_t polished = std::min<std::size_t>(found.size(), refinement_candidates);
  for (std::size_t k = 0; k < polished; ++k) {
    if (best_found > least_lead && found[k].second <= least_lead - slack) break;
    const double refined = std::clamp(
        search.refine(std::max(allowed.low, found[k].first - step), std::min(allowed.high, found[k].first + step)),
        allowed.lowest, allowed.highest);
    found.push_back({refined, search.direct(refined).lead()});
  }
  std::stable_sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.second > y.second; });
  // On a mirror-symmetric part phi and 180 - phi are as good, and which the
  // search finds first turns on the last bits of F_safe (it keeps only leads
  // better than the best found). So the mirror of the best shift is
  // evaluated too, and where its lead is within rounding of the best, the
  // cut below 90 degrees goes first: the design no longer turns on them.
  if (!found.empty() && found.front().second > least_lead) {
    const double best = found.front().first, mirror = -best;
    if (best < -step && mirror >= allowed.lowest && mirror <= allowed.highest) {
      const double lead = search.direct(mirror).lead();
      if (lead >= found.front().second - rounding_tie * radius) found.insert(found.begin(), {mirror, lead});
    }
  }
  for (std::size_t k = 0; k < found.size() && scan.ranked.size() < refinement_candidates; ++k)
    if (scan.ranked.empty() || std::fabs(found[k].first - scan.ranked.back().first) > step)
      scan.ranked.push_back({found[k].first, search.direct(found[k].first)});
  return scan;
}

Trap_design design_for(const Part& part, const Push_function& push, const Safe_function& safe, int preferred,
                       const Trap_options& options) {
  Trap_design design;
  design.preferred = preferred;
  design.orientations = describe_orientations(push);
  const std::size_t p = static_cast<std::size_t>(preferred - 1);
  if (no_trap_exactly(push, p, design)) return design;
  const std::vector<std::array<double, 2>> hull = trap_detail::about_center_of_mass(part, part.hull());
  check_proportions(part, hull);
  check_center_clear(part);

  const Allowed_shifts allowed(options);
  double radius = 0;
  for (const auto& v : hull) radius = std::max(radius, std::hypot(v[0], v[1]));
  // Leads below this are ties to the evaluation and the brute-force check.
  const double least_lead = lead_resolution * part.diameter();
  std::vector<double> alphas;
  for (const auto& s : push.stable_orientations()) alphas.push_back(trap_detail::alpha_on_track_degrees(s));
  const Shift_search search(safe, alphas, p, radius);
  const Shift_scan scan = scan_shifts(search, allowed, radius, least_lead);
  const auto& ranked = scan.ranked;

  const Shift_values best = ranked.front().second;
  design.trap.phi_degrees = 90 - ranked.front().first;
  if (!(best.lead() > least_lead)) {
    design.reason = No_trap_reason::no_separating_shift;
    design.best_shortfall = std::min(0.0, best.lead());
    std::ostringstream out;
    out << "no " << (options.gap_only ? "gap (phi = 90 degrees)" : "allowed cut angle") << " gives "
        << orientation_name(preferred)
        << " a wider safe width than every other orientation; at the best, phi = " << design.trap.phi_degrees
        << " degrees, it falls short by " << std::max(0.0, -best.lead());
    if (scan.budget_reached)
      out << " (the search stopped after " << max_search_evaluations
          << " evaluations: the orientations nearly tie over long stretches of cut angles)";
    design.message = out.str();
    return design;
  }

  // The trap at `shift`, with the width at the middle of its range there
  // and the shifts over which that width still feeds.
  const auto trap_at = [&](double shift, const Shift_values& at) {
    Guillotine_trap trap;
    trap.width = 0.5 * (at.preferred + at.strongest_other);
    trap.width_min = at.strongest_other;
    trap.width_max = at.preferred;
    double shift_low = shift, shift_high = shift;
    if (!options.gap_only) {
      shift_low = search.feeding_end(shift, trap.width, allowed.lowest);
      shift_high = search.feeding_end(shift, trap.width, allowed.highest);
    }
    trap.phi_degrees = 90 - shift;
    trap.phi_min_degrees = 90 - shift_high;
    trap.phi_max_degrees = 90 - shift_low;
    return trap;
  };
  // That trap, checked by the brute-force sweep.
  const auto checked = [&](const Guillotine_trap& trap) {
    Trap_design attempt = design;
    attempt.trap = trap;
    evaluate_design(part, push, safe, 90 - trap.phi_degrees, attempt);
    if (attempt.verified) attempt.status = Trap_status::designed;
    return attempt;
  };
  const auto design_at = [&](double shift, const Shift_values& at) { return checked(trap_at(shift, at)); };
  const auto clean = [](const Trap_design& d) { return d.verified && d.physical_disagreements.empty(); };
  std::optional<Trap_design> first_verified;
  for (const auto& [best_shift, v] : ranked) {
    if (!(v.lead() > least_lead)) break;
    // The shift of largest lead may sit near an end of its feeding range
    // (or on the allowed limit): phi goes to the middle of that range so
    // that both tolerances are useful, and the width to the middle of its
    // range there.
    const Guillotine_trap at_best_shift = trap_at(best_shift, v);
    Guillotine_trap centred = at_best_shift;
    double middle = best_shift;
    if (!options.gap_only) {
      middle = 90 - 0.5 * (at_best_shift.phi_min_degrees + at_best_shift.phi_max_degrees);
      const Shift_values at_middle = search.direct(middle);
      if (at_middle.lead() > least_lead)
        centred = trap_at(middle, at_middle);
      else
        middle = best_shift;
    }
    const Trap_design attempt = checked(centred);
    if (clean(attempt)) return attempt;
    if (attempt.verified && !first_verified) first_verified = attempt;
    // A trap that the physical rule says carries a rejected orientation
    // across does not work in practice. Where the trap at the middle does
    // but the one at the shift of largest lead does not, the shift nearest
    // the middle whose trap does not (by bisection) bounds the range on that
    // side, and phi goes to the middle of what is left (ten more checks, on
    // such parts only).
    if (middle == best_shift) continue;
    const Trap_design at_best = checked(at_best_shift);
    if (!clean(at_best)) continue;
    double kept = best_shift, dropped = middle;
    for (int step = 0; step < 10; ++step) {
      const double between = 0.5 * (kept + dropped);
      if (clean(design_at(between, search.direct(between))))
        kept = between;
      else
        dropped = between;
    }
    const double far_end = middle > best_shift ? 90 - at_best.trap.phi_max_degrees : 90 - at_best.trap.phi_min_degrees;
    const double centre = 0.5 * (far_end + kept);
    const Shift_values at_centre = search.direct(centre);
    Trap_design clipped = at_centre.lead() > least_lead ? design_at(centre, at_centre) : at_best;
    if (!clean(clipped)) clipped = at_best;
    Guillotine_trap& trap = clipped.trap;
    if (middle > best_shift)
      trap.phi_min_degrees = std::max(trap.phi_min_degrees, 90 - kept);
    else
      trap.phi_max_degrees = std::min(trap.phi_max_degrees, 90 - kept);
    return clipped;
  }
  if (first_verified) return *first_verified;
  throw std::logic_error("guillotine trap: the brute-force check rejected every candidate design for " +
                         orientation_name(preferred) + " of " + (part.name().empty() ? "the part" : part.name()));
}

}  // namespace

double Guillotine_trap::phi_tolerance_degrees() const {
  return std::min(phi_degrees - phi_min_degrees, phi_max_degrees - phi_degrees);
}
double Guillotine_trap::width_tolerance() const { return std::min(width - width_min, width_max - width); }
double Guillotine_trap::opening_length() const { return width / std::sin(phi_degrees * degree); }

void validate(const Trap_options& options, const Push_function& push) {
  if (options.orientation < 0 || static_cast<std::size_t>(options.orientation) > push.size())
    throw Invalid_option("orientation " + std::to_string(options.orientation) +
                         ": the part's stable orientations are numbered 1 to " + std::to_string(push.size()));
  if (!std::isfinite(options.min_trap_angle_degrees) || options.min_trap_angle_degrees < 0 ||
      options.min_trap_angle_degrees >= 90)
    throw Invalid_option("the minimum trap angle must lie in [0, 90) degrees");
}

namespace {

// For a cut angle that separates nothing, the safe widths at the best one.
Trap_design with_widths_at_best_phi(Trap_design design, const Safe_function& safe) {
  if (design.reason == No_trap_reason::no_separating_shift)
    for (auto& o : design.orientations) o.safe_width = safe(o.alpha_degrees + 90 - design.trap.phi_degrees);
  return design;
}

}  // namespace

Trap_design design_guillotine_trap(const Part& part, const Push_function& push, const Safe_function& safe,
                                   const Trap_options& options) {
  validate(options, push);
  if (options.orientation != 0)
    return with_widths_at_best_phi(design_for(part, push, safe, options.orientation, options), safe);

  // The most probable orientation that some trap feeds.
  std::vector<std::size_t> order(push.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return push.stable_orientations()[a].probability > push.stable_orientations()[b].probability;
  });
  Trap_design first;
  for (std::size_t k = 0; k < order.size(); ++k) {
    Trap_design d = design_for(part, push, safe, push.stable_orientations()[order[k]].index, options);
    if (d.status == Trap_status::designed) return d;
    if (k == 0) first = std::move(d);
  }
  if (first.reason != No_trap_reason::single_orientation)
    first.message = "no stable orientation can be fed; for the most probable, " + orientation_name(first.preferred) +
                    ": " + first.message;
  return with_widths_at_best_phi(std::move(first), safe);
}

}  // namespace partfeed
