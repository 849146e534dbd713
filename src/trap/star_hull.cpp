#include "trap/star_hull.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "core/exact_kernel.h"
#include "trap/angular_intervals.h"

namespace partfeed::trap_detail {

namespace {

constexpr double two_pi = 6.283185307179586476925286766559;

// `x` in doubles: the middle of its interval where that is at most `room`
// wide, else its exact value, rounded.
double to_double_within(const exact::FT& x, double room) {
  const auto [low, high] = CGAL::to_interval(x);
  return high - low <= room ? 0.5 * (low + high) : CGAL::to_double(x.exact());
}

// The same to within a few units in its last place.
double to_close_double(const exact::FT& x) {
  const auto [low, high] = CGAL::to_interval(x);
  return to_double_within(x, 1e-15 * std::fabs(0.5 * (low + high)));
}

// Coordinates in doubles to 1e-13 of the part's size whatever the lazy
// numbers' state: the middle of a number's interval where that is that
// narrow (almost always: then the value CGAL's to_double gives), else its
// exact value. (to_double accepts an interval 1e-5 of the number wide: where
// a small part lies far from the origin, its differences from C cancel that
// much, and its angles and distances would be no better.)
class Coordinates {
 public:
  explicit Coordinates(const std::vector<exact::Vector>& from_c) {
    double reach = 0;
    for (const auto& v : from_c)
      for (const auto& [low, high] : {CGAL::to_interval(v.x()), CGAL::to_interval(v.y())})
        reach = std::max({reach, std::fabs(low), std::fabs(high)});
    room_ = 1e-13 * reach;
  }
  double operator()(const exact::FT& x) const { return to_double_within(x, room_); }
  double angle(const exact::Vector& v) const {
    const double a = std::atan2((*this)(v.y()), (*this)(v.x()));
    return a < 0 ? a + two_pi : a;
  }

 private:
  double room_ = 0;
};

// The ray parameter at which the ray C + t d meets the line through a, b,
// in units of |d| (exact; the ray is known to cross the edge).
exact::FT ray_parameter(const exact::Vector& a_from_c, const exact::Vector& edge, const exact::Vector& d) {
  return CGAL::determinant(a_from_c, edge) / CGAL::determinant(d, edge);
}

// Sets each piece's `opposite` (see Radial_piece): the piece whose begin
// lies nearest half a turn from its own, where that is within rounding, the
// side, and the crossing there. `begin_vertex[k]` is a vertex in the
// direction of piece k's begin. Only begins within rounding are tested (a
// neighbour's either side of the rounded opposite angle), so the exact test
// runs on symmetric and near-degenerate parts only; in plain rationals, not
// the lazy kernel: on centrally symmetric parts every begin has one exactly
// opposite, where the lazy kernel's filter fails and its exact evaluation
// made the build of a 10^5-vertex ellipse four times as slow.
void link_opposite_begins(Star_hull& hull, const std::vector<Rational_point>& vertices, const Rational_point& center,
                          const std::vector<std::size_t>& begin_vertex) {
  auto& pieces = hull.pieces;
  const std::size_t count = pieces.size(), n = vertices.size();
  if (count < 2) return;
  std::vector<std::optional<Rational_point>> from_c(count);  // begins' vectors from C, made once, where needed
  const auto begin_vector = [&](std::size_t k) -> const Rational_point& {
    if (!from_c[k]) {
      const Rational_point& v = vertices[begin_vertex[k]];
      from_c[k] = Rational_point{v.x - center.x, v.y - center.y};
    }
    return *from_c[k];
  };
  constexpr double near = 1e-9;  // radians; rounded angles are within 1e-12
  for (std::size_t k = 0; k < count; ++k) {
    const double target = pieces[k].begin + 0.5 * two_pi;
    const std::size_t holding = interval_at(pieces, target);
    const auto apart = [&](std::size_t j) { return std::fabs(std::remainder(pieces[j].begin - target, two_pi)); };
    const std::size_t nearest = apart((holding + 1) % count) < apart(holding) ? (holding + 1) % count : holding;
    if (nearest == k || apart(nearest) > near) continue;
    // The side of -u from w: the sign of -cross(w, u).
    const Rational_point& u = begin_vector(k);
    const Rational_point& w = begin_vector(nearest);
    pieces[k].opposite = {nearest, sgn(w.y * u.x - w.x * u.y)};
  }
  // The crossings there, in doubles where the ray meets the edge at a
  // healthy angle (as on a centrally symmetric part with C a hair off its
  // centre, where every begin has one all but opposite: exact crossings made
  // the build of a 10^5-vertex ellipse 2.3 s instead of 0.3), exactly where
  // it is almost edge-on.
  constexpr double edge_on = 1e-3;  // the sine of the angle between ray and edge
  for (std::size_t k = 0; k < count; ++k) {
    Radial_piece::Opposite& opposite = pieces[k].opposite;
    if (opposite.piece == no_piece || opposite.side == 0) continue;
    opposite.holding = opposite.side > 0 ? opposite.piece : (opposite.piece + count - 1) % count;
    const Radial_piece& holding = pieces[opposite.holding];
    if (holding.edge == no_edge) continue;  // (distance 0: C itself)
    const Plane_vector along{-pieces[k].begin_direction.x, -pieces[k].begin_direction.y};
    const double length = std::hypot(along.x, along.y);
    if ((along.x * holding.normal.x + along.y * holding.normal.y) / length > edge_on) {
      opposite.distance = radial_distance(holding, along);
      continue;
    }
    const Rational_point& u = begin_vector(k);
    const Rational_point& a = vertices[holding.edge];
    const Rational_point& b = vertices[(holding.edge + 1) % n];
    // C + t (-u) on the line through a and b: t = det(a - C, b - a) / det(-u, b - a).
    const Rational ex = b.x - a.x, ey = b.y - a.y;
    const Rational t = ((a.x - center.x) * ey - (a.y - center.y) * ex) / (u.y * ex - u.x * ey);
    opposite.distance = t.get_d() * length;
  }
}

}  // namespace

Star_hull build_star_hull(const Part& part) {
  const auto& vertices = part.vertices();
  const std::size_t n = vertices.size();
  const exact::Point c = exact::to_point(part.center_of_mass());
  std::vector<exact::Vector> from_c;
  from_c.reserve(n);
  for (const auto& v : vertices) from_c.push_back(exact::to_point(v) - c);
  const Coordinates coordinates(from_c);

  // Event directions: the distinct directions of the vertices from C, in
  // counter-clockwise order from +x, equal ones by index. The farthest edge
  // can only change there. The vertices are sorted by their angles in
  // doubles first, then put in exact order by insertion, which costs one
  // exact comparison per vertex plus one per pair that rounding misordered
  // (a few), not n log n. (`before` is a strict total order, so the order
  // is the same whichever sort makes it.)
  std::vector<std::size_t> order;
  std::vector<exact::Kernel_direction> direction(n);
  std::vector<double> approximate_angle(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (from_c[i] == CGAL::NULL_VECTOR) continue;
    order.push_back(i);
    direction[i] = exact::Kernel_direction(from_c[i]);
    approximate_angle[i] = coordinates.angle(from_c[i]);
  }
  // (stable_sort: std::sort degrades to heap sort on input already in
  // angular order, as most outlines are.)
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return approximate_angle[a] < approximate_angle[b]; });
  const auto before = [&](std::size_t a, std::size_t b) {
    return direction[a] < direction[b] || (a < b && direction[a] == direction[b]);
  };
  // (Many vertices on nearly one ray, misordered by rounding, would make the
  // insertion quadratic: past a few swaps per vertex, an exact sort.)
  std::size_t swaps = 0;
  for (std::size_t k = 1; k < order.size() && swaps <= 4 * order.size(); ++k)
    for (std::size_t j = k; j > 0 && before(order[j], order[j - 1]); --j, ++swaps) std::swap(order[j], order[j - 1]);
  if (swaps > 4 * order.size()) std::stable_sort(order.begin(), order.end(), before);
  constexpr std::size_t none = static_cast<std::size_t>(-1);
  std::vector<std::size_t> event_of(n, none);
  std::vector<exact::Vector> event_vector;
  std::vector<std::size_t> event_vertex;  // a vertex in that direction
  std::vector<double> event_angle;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    if (event_vector.empty() || direction[order[k - 1]] != direction[i]) {
      event_vector.push_back(from_c[i]);
      // (Never below the previous one: the pieces' begins ascend as their
      // exact directions do, to ties where rounding would invert them.)
      event_angle.push_back(event_angle.empty() ? approximate_angle[i]
                                                : std::max(approximate_angle[i], event_angle.back()));
      event_vertex.push_back(i);
    }
    event_of[i] = event_vector.size() - 1;
  }
  const std::size_t events = event_vector.size();
  // C lies strictly inside the hull, so the hull's vertex directions (among
  // these) leave no gap of 180 degrees or more: every interval between
  // consecutive events is narrower than a half turn, and the sum of its end
  // vectors points strictly inside it.
  if (events < 3) throw std::logic_error("star hull: fewer than three vertex directions around the center of mass");
  for (std::size_t k = 0; k < events; ++k)
    if (CGAL::orientation(event_vector[k], event_vector[(k + 1) % events]) != CGAL::LEFT_TURN)
      throw std::logic_error("star hull: a gap of half a turn between vertex directions");

  // For every interval, the edge whose crossing is farthest from C. An edge
  // seen from C sweeps the intervals between its end points' directions;
  // edges on a line through C sweep none (their points are reached as limits
  // of their neighbours). Crossings are compared along the interval's
  // inside ray (the sum of its end vectors), and made only where a second
  // edge sweeps an interval: on a part star-shaped about C, nowhere.
  std::vector<std::size_t> farthest(events, none);
  std::vector<std::optional<exact::FT>> farthest_parameter(events);
  std::vector<std::optional<exact::Vector>> inside(events);  // made once, where needed
  const auto inside_of = [&](std::size_t k) -> const exact::Vector& {
    if (!inside[k]) inside[k] = event_vector[k] + event_vector[(k + 1) % events];
    return *inside[k];
  };
  const auto edge_from = [&](std::size_t i) { return from_c[(i + 1) % n] - from_c[i]; };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const auto turn = CGAL::orientation(from_c[i], from_c[j]);
    if (turn == CGAL::COLLINEAR) continue;
    std::size_t first = turn == CGAL::LEFT_TURN ? event_of[i] : event_of[j];
    const std::size_t last = turn == CGAL::LEFT_TURN ? event_of[j] : event_of[i];
    std::optional<exact::Vector> edge;
    for (std::size_t k = first; k != last; k = (k + 1) % events) {
      if (farthest[k] == none) {
        farthest[k] = i;
        continue;
      }
      if (!farthest_parameter[k])
        farthest_parameter[k] = ray_parameter(from_c[farthest[k]], edge_from(farthest[k]), inside_of(k));
      if (!edge) edge = edge_from(i);
      exact::FT t = ray_parameter(from_c[i], *edge, inside_of(k));
      if (t > *farthest_parameter[k]) {
        farthest[k] = i;
        farthest_parameter[k] = std::move(t);
      }
    }
  }

  // Numeric pieces, merged where the same edge continues.
  const auto approximate = [&](const exact::Vector& v) { return Plane_vector{coordinates(v.x()), coordinates(v.y())}; };
  // The distance from C along event k's direction to the piece's edge: a
  // vertex's own where the edge ends on that ray; else (the ray passes
  // another edge's vertex there, and the star hull steps) the crossing.
  const auto at_event = [&](const Radial_piece& piece, std::size_t k) {
    if (piece.edge == none) return 0.0;
    for (const std::size_t i : {piece.edge, (piece.edge + 1) % n})
      if (event_of[i] == k) {
        const Plane_vector v = approximate(from_c[i]);
        return std::hypot(v.x, v.y);
      }
    return radial_distance(piece, approximate(event_vector[k]));
  };
  Star_hull hull;
  hull.pieces.reserve(events);
  std::vector<std::size_t> begin_vertex;  // a vertex in the direction of each piece's begin
  begin_vertex.reserve(events);
  for (std::size_t k = 0; k < events; ++k) {
    double begin = event_angle[k];
    double end = k + 1 < events ? event_angle[k + 1] : event_angle[0] + two_pi;
    end = std::max(end, begin);
    if (!hull.pieces.empty() && hull.pieces.back().edge == farthest[k] && farthest[k] != none) {
      hull.pieces.back().end = end;
      continue;
    }
    if (!hull.pieces.empty()) hull.pieces.back().at_end = at_event(hull.pieces.back(), k);
    Radial_piece piece;
    piece.begin = begin;
    piece.end = end;
    piece.edge = farthest[k];
    piece.begin_direction = approximate(event_vector[k]);
    if (piece.edge != none) {
      const std::size_t i = piece.edge;
      const exact::Vector edge = from_c[(i + 1) % n] - from_c[i];
      const Plane_vector a = approximate(from_c[i]), e = approximate(edge);
      const double length = std::hypot(e.x, e.y);
      // det(a, e) / |e| is the distance from C to the edge's line, signed by
      // the side C lies on. (Where rounding could turn that sign, C lies on
      // the line to rounding: then exactly, or the normal would point in.)
      double area = a.x * e.y - a.y * e.x;
      if (std::fabs(area) <= 8 * std::numeric_limits<double>::epsilon() * (std::fabs(a.x * e.y) + std::fabs(a.y * e.x)))
        area = to_close_double(CGAL::determinant(from_c[i], edge));
      piece.normal = area > 0 ? Plane_vector{e.y / length, -e.x / length} : Plane_vector{-e.y / length, e.x / length};
      piece.distance = std::fabs(area) / length;
    }
    piece.at_begin = at_event(piece, k);
    hull.pieces.push_back(piece);
    begin_vertex.push_back(event_vertex[k]);
  }
  hull.pieces.back().at_end = at_event(hull.pieces.back(), 0);
  if (hull.pieces.size() > 1 && hull.pieces.front().edge == hull.pieces.back().edge &&
      hull.pieces.front().edge != none) {
    Radial_piece& front = hull.pieces.front();
    const Radial_piece& back = hull.pieces.back();
    front.begin = back.begin - two_pi;
    front.begin_direction = back.begin_direction;
    front.at_begin = back.at_begin;
    begin_vertex.front() = begin_vertex.back();
    hull.pieces.pop_back();
    begin_vertex.pop_back();
  }
  link_opposite_begins(hull, vertices, part.center_of_mass(), begin_vertex);

  return hull;
}

double radial_distance(const Radial_piece& piece, const Plane_vector& direction) {
  if (piece.edge == no_edge) return 0;
  return piece.distance * std::hypot(direction.x, direction.y) /
         (direction.x * piece.normal.x + direction.y * piece.normal.y);
}

}  // namespace partfeed::trap_detail
