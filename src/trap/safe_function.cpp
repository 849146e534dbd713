#include "partfeed/safe_function.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "trap/part_frame.h"
#include "trap/safe_width.h"
#include "trap/star_hull.h"
#include "trap/support_cones.h"

namespace partfeed {

using trap_detail::Bound_kind;
using trap_detail::no_edge;

namespace {

constexpr double pi = 3.14159265358979323846264338327950;
constexpr double degree = pi / 180;

long edge_id(std::size_t edge) { return edge == no_edge ? -1 : static_cast<long>(edge); }

}  // namespace

struct Safe_function::Impl {
  trap_detail::Star_hull star_hull;
  trap_detail::Cone_index cone_index;
  std::vector<std::array<double, 2>> hull;  // Part::hull() in the part frame
  std::vector<Rational_point> exact_hull;    // Part::hull(), input coordinates
  std::vector<std::size_t> input_indices;
  std::size_t vertex_count = 0;

  std::once_flag samples_built, pieces_built;
  std::vector<double> samples;
  std::vector<Safe_piece> pieces;

  // The hull vertex farthest along `sign` * (+x) once turned by alpha: the
  // largest x, the first in hull order among equal ones, as a pass over the
  // hull finds it. The hull's edge directions turn monotonically, so a
  // binary search where they turn past the perpendicular lands at the
  // farthest vertex in exact arithmetic; in doubles, on a run of vertices
  // collinear to rounding, anywhere in the run. So the search goes on from
  // there both ways while x stays within its rounding of the largest found:
  // beyond, x falls (it is unimodal along the hull) by more than rounding
  // can hide. O(log h), plus the run.
  std::size_t extreme_hull_vertex(double alpha, double sign) const {
    const double c = std::cos(alpha), s = std::sin(alpha);
    const std::size_t h = hull.size();
    const auto x_of = [&](std::size_t i) { return sign * (c * hull[i][0] - s * hull[i][1]); };
    // Along u = sign (c, -s), x grows on the edges turned less than a
    // quarter turn from u: the farthest vertex begins the first edge turned
    // at least a quarter turn past it.
    double target = std::atan2(-sign * s, sign * c) + pi / 2;
    const double first = edge_angles.front();
    while (target < first) target += 2 * pi;
    while (target >= first + 2 * pi) target -= 2 * pi;
    const std::size_t found =
        static_cast<std::size_t>(std::lower_bound(edge_angles.begin(), edge_angles.end(), target) - edge_angles.begin()) % h;
    std::size_t best = found;
    double best_x = x_of(found);
    const double rounding = 8 * std::numeric_limits<double>::epsilon() * hull_radius;  // of x, twice over
    for (const std::size_t step : {std::size_t(1), h - 1})  // ahead along the hull, and back
      for (std::size_t i = (found + step) % h, k = 1; k < h; i = (i + step) % h, ++k) {
        const double x = x_of(i);
        if (x > best_x || (x == best_x && i < best)) best_x = x, best = i;
        if (x < best_x - rounding) break;
      }
    return best;
  }
  double hull_radius = 0;  // the largest distance of a hull vertex from C
  // Direction of each hull edge i (from vertex i to i + 1), radians, made
  // increasing from the first, to rounding (a strictly convex hull turns
  // through one full turn).
  std::vector<double> edge_angles;

  Support_cone_edges cone_edges(std::size_t cone) const {
    const auto& cones = cone_index.cones;
    if (cone >= cones.size()) return {};
    return {edge_id(cones[cone].ahead.edge), edge_id(cones[cone].behind.edge)};
  }

  static double radians(double alpha_degrees) {
    if (!std::isfinite(alpha_degrees)) throw std::invalid_argument("Safe_function: the orientation is not finite");
    return std::remainder(alpha_degrees, 360.0) * degree;
  }

  Safe_value evaluate(double alpha_degrees) const {
    const double alpha = radians(alpha_degrees);
    const trap_detail::Safe_width w = trap_detail::safe_width(cone_index, alpha);
    Safe_value value;
    value.width = w.width;
    switch (w.kind) {
      case Bound_kind::fall_forward:
        value.bound.kind = Safe_bound_kind::fall_forward;
        value.bound.hull_vertex = extreme_hull_vertex(alpha, +1);
        break;
      case Bound_kind::fall_backward:
        value.bound.kind = Safe_bound_kind::fall_backward;
        value.bound.hull_vertex = extreme_hull_vertex(alpha, -1);
        break;
      case Bound_kind::topple:
        value.bound.kind = Safe_bound_kind::topple;
        value.bound.cone = cone_edges(w.behind_cone);
        break;
      case Bound_kind::topple_between:
        value.bound.kind = Safe_bound_kind::topple_between;
        value.bound.cone = cone_edges(w.behind_cone);
        value.bound.other_cone = cone_edges(w.ahead_cone);
        break;
    }
    return value;
  }

  double width(double alpha_degrees) const { return trap_detail::safe_width(cone_index, radians(alpha_degrees)).width; }

  void build_samples() {
    samples.resize(sample_count);
    for (std::size_t k = 0; k < sample_count; ++k) samples[k] = width(k * sample_step_degrees());
  }

  // The exact orientation between two bounds in [low, high], when the part
  // falls (forward, or backward) over adjacent hull vertices on either side:
  // the edge between them is then perpendicular to the track, at
  // 90 - angle(edge) or 270 - angle(edge) degrees.
  std::optional<Direction> exact_break(const Safe_bound& before, const Safe_bound& after, double low,
                                       double high) const {
    const bool falls = before.kind == Safe_bound_kind::fall_forward || before.kind == Safe_bound_kind::fall_backward;
    if (!falls || after.kind != before.kind) return std::nullopt;
    const std::size_t h = exact_hull.size(), i = before.hull_vertex, j = after.hull_vertex;
    if (j != (i + 1) % h && i != (j + 1) % h) return std::nullopt;
    const Rational_point& a = exact_hull[i];
    const Rational_point& b = exact_hull[j];
    const Direction edge(b.x - a.x, b.y - a.y);
    for (const Direction& candidate : {Direction(0, 1) - edge, Direction(0, -1) - edge}) {
      const double d = candidate.degrees();
      // (Ties between the two vertices are kept by the first offered, to
      // rounding: allow ten times the bisection tolerance.)
      if (d >= low - 10 * break_tolerance_degrees && d <= high + 10 * break_tolerance_degrees) return candidate;
    }
    return std::nullopt;
  }

  // A change of bound, bracketed: `bound` holds from `after` on.
  struct Break {
    double before = 0, after = 0;
    Safe_bound bound;
  };

  // Where a fall over one hull vertex gives way to a fall over a neighbour
  // in [low, high]: where the hull edge between them stands perpendicular to
  // the track (exact_break), mostly the next change of bound on a convex
  // part. When the bounds within break_tolerance_degrees either side of it,
  // and halfway there, say so, the walk takes that bracket instead of
  // bisecting for one (three evaluations instead of some twenty).
  std::optional<Break> fall_break_at_edge(const Safe_bound& at_low, double low, double high,
                                          const Safe_bound& at_high) const {
    if (at_low.kind != Safe_bound_kind::fall_forward && at_low.kind != Safe_bound_kind::fall_backward)
      return std::nullopt;
    const std::size_t h = exact_hull.size();
    for (const std::size_t neighbour : {(at_low.hull_vertex + 1) % h, (at_low.hull_vertex + h - 1) % h}) {
      Safe_bound next = at_low;
      next.hull_vertex = neighbour;
      const std::optional<Direction> exact = exact_break(at_low, next, low, high);
      if (!exact) continue;
      const double at = exact->degrees();
      const double before = std::max(low, at - 0.5 * break_tolerance_degrees);
      const double after = std::min(high, at + 0.5 * break_tolerance_degrees);
      if (!(before < after)) continue;
      if (before > low && evaluate(before).bound != at_low) continue;
      if ((after < high ? evaluate(after).bound : at_high) != next) continue;
      // Bisection might find another change before this one; so might this
      // shortcut, but not where the bound between `low` and the bracket is
      // another, as at the middle of the way there.
      const double middle = 0.5 * (low + before);
      if (before - low > break_tolerance_degrees && evaluate(middle).bound != at_low) continue;
      return Break{before, after, next};
    }
    return std::nullopt;
  }

  // Whether F_safe could change by more than a quarter of its smaller value
  // at the ends of [a, b] (it changes by at most 2 radius per radian: a
  // chord's projection on the track turns no faster); not where both are 0,
  // where F_safe is 0 throughout, mostly.
  bool changes_fast(double a, double width_a, double b, double width_b) const {
    const double change = 2 * hull_radius * (b - a) * degree;
    return std::max(width_a, width_b) > 0 && change > walk_change_fraction * std::min(width_a, width_b);
  }

  // The orientations the pieces walk starts from: the samples, and between
  // two of them more where F_safe changes fast. On a long thin part F_safe is
  // small near the orientations that stand it across the track, and its
  // bounds change there within a fraction of a sample step: on thirty
  // hexagons to nonagons with one vertex drawn out 10^2 to 10^7 times, a
  // walk over the samples alone missed pieces on 12. Those intervals are
  // halved level by level, down to 1/256 of a sample step, while they are
  // few: at most an eighth of a level's (there, under 5%). Where more are,
  // F_safe is small nearly everywhere (C a hair inside the hull's boundary)
  // and halving would multiply the walk's cost without a feature to resolve:
  // the walk then starts from the samples alone. So the walk evaluates at
  // most about 1.6 times as many starting points as there are samples.
  std::vector<std::pair<double, Safe_value>> walk_start() const {
    std::vector<std::pair<double, Safe_value>> points;
    for (std::size_t k = 0; k <= sample_count; ++k) {
      const double alpha = k * sample_step_degrees();
      points.emplace_back(alpha, evaluate(alpha));
    }
    for (int level = 0; level < max_walk_refinement; ++level) {
      std::vector<std::size_t> halved;
      for (std::size_t i = 0; i + 1 < points.size(); ++i)
        if (changes_fast(points[i].first, points[i].second.width, points[i + 1].first, points[i + 1].second.width))
          halved.push_back(i);
      if (halved.empty() || halved.size() > (points.size() - 1) / most_halved_per_level) break;
      std::vector<std::pair<double, Safe_value>> finer;
      finer.reserve(points.size() + halved.size());
      std::size_t next = 0;
      for (std::size_t i = 0; i < points.size(); ++i) {
        finer.push_back(points[i]);
        if (next < halved.size() && halved[next] == i) {
          const double middle = 0.5 * (points[i].first + points[i + 1].first);
          finer.emplace_back(middle, evaluate(middle));
          ++next;
        }
      }
      points = std::move(finer);
    }
    return points;
  }
  static constexpr int max_walk_refinement = 8;
  static constexpr double walk_change_fraction = 0.25;
  static constexpr std::size_t most_halved_per_level = 8;  // one interval in eight

  void build_pieces() {
    const std::vector<std::pair<double, Safe_value>> start = walk_start();
    Safe_piece current{0, 0, start.front().second.bound, std::nullopt};
    // Ends the current piece at `at` (exactly at `exact`, when known) and
    // begins one bounded by `bound` there.
    const auto change_to = [&](const Safe_bound& bound, double at, const std::optional<Direction>& exact) {
      current.end_degrees = at;
      pieces.push_back(current);
      current = {at, at, bound, exact};
    };
    for (std::size_t k = 0; k + 1 < start.size(); ++k) {
      double low = start[k].first;
      const double high = start[k + 1].first;
      Safe_bound at_low = start[k].second.bound;
      const Safe_bound& at_high = start[k + 1].second.bound;
      // The shortcut at a hull edge only where F_safe changes slowly: where
      // it changes fast, a detour can hide between the two checks it makes.
      const bool slow = !changes_fast(low, start[k].second.width, high, start[k + 1].second.width);
      // Walk every change of bound between the two points, left to right.
      while (at_low != at_high) {
        if (high - low <= break_tolerance_degrees) {  // too close to halve: the change is at `high`
          const std::optional<Direction> exact = exact_break(current.bound, at_high, low, high);
          change_to(at_high, exact ? exact->degrees() : high, exact);
          break;
        }
        double a = low, b = high;
        Safe_bound after;
        const std::optional<Break> at_edge = slow ? fall_break_at_edge(at_low, low, high, at_high) : std::nullopt;
        if (at_edge) {
          a = at_edge->before, b = at_edge->after, after = at_edge->bound;
        } else {
          while (b - a > break_tolerance_degrees) {
            const double middle = 0.5 * (a + b);
            if (evaluate(middle).bound == at_low)
              a = middle;
            else
              b = middle;
          }
          after = evaluate(b).bound;
        }
        const std::optional<Direction> exact = exact_break(current.bound, after, a, b);
        change_to(after, exact ? exact->degrees() : b, exact);
        low = b;
        at_low = after;
      }
    }
    current.end_degrees = 180;
    pieces.push_back(current);
    // A bound that holds at a single orientation (a tie exactly at a
    // sample, such as two vertices level at 0 degrees) is not a piece: it
    // goes to the next piece, or, at 180 degrees, to the one before.
    std::vector<Safe_piece> kept;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const bool empty = pieces[i].end_degrees <= pieces[i].begin_degrees;
      if (empty && i + 1 < pieces.size()) {
        pieces[i + 1].begin_degrees = pieces[i].begin_degrees;
        if (!pieces[i + 1].exact_begin) pieces[i + 1].exact_begin = pieces[i].exact_begin;
        continue;
      }
      if (empty && !kept.empty()) {
        kept.back().end_degrees = pieces[i].end_degrees;
        continue;
      }
      kept.push_back(pieces[i]);
    }
    pieces = std::move(kept);
  }
};

Safe_function::Safe_function(const Part& part) : impl_(std::make_shared<Impl>()) {
  impl_->star_hull = trap_detail::build_star_hull(part);
  impl_->cone_index = trap_detail::Cone_index(trap_detail::support_cones(impl_->star_hull));
  impl_->hull = trap_detail::about_center_of_mass(part, part.hull());
  const auto& hull = impl_->hull;
  for (const auto& v : hull) impl_->hull_radius = std::max(impl_->hull_radius, std::hypot(v[0], v[1]));
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const auto& a = hull[i];
    const auto& b = hull[(i + 1) % hull.size()];
    double angle = std::atan2(b[1] - a[1], b[0] - a[0]);
    // (A decrease of more than a half turn is the one wrap; a smaller one
    // is rounding on nearly collinear edges, which the search goes past.)
    if (!impl_->edge_angles.empty() && angle < impl_->edge_angles.back() - pi) angle += 2 * pi;
    impl_->edge_angles.push_back(angle);
  }
  impl_->exact_hull = part.hull();
  impl_->input_indices = part.input_indices();
  impl_->vertex_count = part.vertices().size();
}

Safe_value Safe_function::at(double alpha_degrees) const { return impl_->evaluate(alpha_degrees); }

double Safe_function::operator()(double alpha_degrees) const { return impl_->width(alpha_degrees); }

const std::vector<double>& Safe_function::samples() const {
  std::call_once(impl_->samples_built, [this] { impl_->build_samples(); });
  return impl_->samples;
}

const std::vector<Safe_piece>& Safe_function::pieces() const {
  std::call_once(impl_->pieces_built, [this] { impl_->build_pieces(); });
  return impl_->pieces;
}

std::size_t Safe_function::star_hull_size() const { return impl_->star_hull.pieces.size(); }
std::size_t Safe_function::support_cone_count() const { return impl_->cone_index.cones.size(); }
std::vector<std::array<double, 2>> Safe_function::star_hull_outline() const {
  // Each piece's two ends; consecutive ends in one direction are joined by
  // the radial jump between them, and pieces with no boundary pass through C.
  std::vector<std::array<double, 2>> outline;
  auto add = [&](double r, double theta) {
    const std::array<double, 2> p{r * std::cos(theta), r * std::sin(theta)};
    if (outline.empty() || outline.back() != p) outline.push_back(p);
  };
  for (const auto& piece : impl_->star_hull.pieces) {
    add(piece.at_begin, piece.begin);
    add(piece.at_end, piece.end);
  }
  return outline;
}

std::string Safe_function::describe(const Safe_bound& bound) const {
  const Impl& impl = *impl_;
  auto edge_name = [&](long edge) {
    if (edge < 0) return std::string("no boundary (the center of mass is outside the part there)");
    const std::size_t i = static_cast<std::size_t>(edge);
    std::ostringstream out;
    out << "edge " << impl.input_indices[i] << "-" << impl.input_indices[(i + 1) % impl.vertex_count];
    return out.str();
  };
  auto vertex_name = [&](std::size_t hull_vertex) {
    std::ostringstream name;
    const Rational_point& v = impl.exact_hull[hull_vertex];
    name << "(" << v.x.get_d() << ", " << v.y.get_d() << ")";
    return name.str();
  };
  auto cone_name = [&](const Support_cone_edges& cone) {
    return "the support cone between " + edge_name(cone.ahead_edge) + " and " + edge_name(cone.behind_edge);
  };
  std::ostringstream out;
  switch (bound.kind) {
    case Safe_bound_kind::fall_forward:
      out << "falls forward: hull vertex " << bound.hull_vertex << " " << vertex_name(bound.hull_vertex)
          << " is the part's front";
      break;
    case Safe_bound_kind::fall_backward:
      out << "falls backward: hull vertex " << bound.hull_vertex << " " << vertex_name(bound.hull_vertex)
          << " is the part's rear";
      break;
    case Safe_bound_kind::topple:
      out << "topples: the shortest chord of " << cone_name(bound.cone);
      break;
    case Safe_bound_kind::topple_between:
      if (bound.cone.ahead_edge < 0 && bound.cone.behind_edge < 0)
        out << "topples forward: of the support segments that reach behind C, " << cone_name(bound.other_cone)
            << " reaches farthest ahead, short of the part's front";
      else
        out << "topples: " << cone_name(bound.cone) << " reaches behind C, " << cone_name(bound.other_cone)
            << " ahead of it";
      break;
  }
  return out.str();
}

}  // namespace partfeed
