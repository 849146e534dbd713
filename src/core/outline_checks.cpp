#include "core/outline_checks.h"

#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <numeric>
#include <string>

#include "core/hull_kernel.h"
#include "partfeed/errors.h"

namespace partfeed {

namespace {

std::string point_text(const Rational_point& p) { return "(" + p.x.get_str() + ", " + p.y.get_str() + ")"; }

std::string vertex_text(std::size_t input_index) { return "vertex " + std::to_string(input_index); }

// The outline as the checks see it: input indices of the vertices still in
// play, and the kernel points of the whole input.
struct Working_outline {
  const std::vector<Rational_point>& input;
  const std::vector<exact::Point>& points;
  std::vector<std::size_t> kept;

  std::size_t size() const { return kept.size(); }
  const exact::Point& point(std::size_t i) const { return points[kept[i]]; }
  const Rational_point& vertex(std::size_t i) const { return input[kept[i]]; }
};

std::string edge_text(const Working_outline& o, std::size_t i) {
  const std::size_t j = (i + 1) % o.size();
  return "edge " + std::to_string(o.kept[i]) + "-" + std::to_string(o.kept[j]);
}

// The least common multiple of the denominators, when it is small enough to
// keep the scaled coordinates cheap; else 1.
Rational common_scale(const std::vector<Rational_point>& outline) {
  mpz_class scale = 1;
  for (const auto& p : outline)
    for (const Rational* c : {&p.x, &p.y}) {
      if (c->get_den() == 1) continue;
      mpz_lcm(scale.get_mpz_t(), scale.get_mpz_t(), c->get_den_mpz_t());
      if (mpz_sizeinbase(scale.get_mpz_t(), 2) > 256) return 1;
    }
  return Rational(scale);
}

exact::Point scaled_point(const Rational_point& p, const Rational& scale) {
  return {exact::to_ft(Rational(p.x * scale)), exact::to_ft(Rational(p.y * scale))};
}

std::vector<exact::Point> kernel_points(const std::vector<Rational_point>& outline, const Rational& scale) {
  std::vector<exact::Point> points;
  points.reserve(outline.size());
  for (const auto& p : outline) points.push_back(scaled_point(p, scale));
  return points;
}

// Input indices without cyclically repeated consecutive vertices.
std::vector<std::size_t> without_repeats(const std::vector<exact::Point>& points) {
  std::vector<std::size_t> kept;
  kept.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!kept.empty() && points[kept.back()] == points[i]) continue;
    kept.push_back(i);
  }
  while (kept.size() > 1 && points[kept.back()] == points[kept.front()]) kept.pop_back();
  return kept;
}

std::size_t distinct_count(std::vector<exact::Point> points) {
  std::sort(points.begin(), points.end(), [](const exact::Point& a, const exact::Point& b) {
    return CGAL::compare_xy(a, b) == CGAL::SMALLER;
  });
  return static_cast<std::size_t>(std::unique(points.begin(), points.end()) - points.begin());
}

[[noreturn]] void throw_degenerate(const std::vector<exact::Point>& points) {
  const std::size_t distinct = distinct_count(points);
  if (distinct < 3)
    throw Invalid_part("the outline has " + std::to_string(distinct) + " distinct vertices; a part needs at least three");
  throw Invalid_part("all vertices of the outline are collinear (zero area)");
}

enum class Turn { left, right, straight_on, doubles_back };

Turn turn_at(const exact::Point& a, const exact::Point& b, const exact::Point& c) {
  switch (CGAL::orientation(a, b, c)) {
    case CGAL::LEFT_TURN:
      return Turn::left;
    case CGAL::RIGHT_TURN:
      return Turn::right;
    default:
      return (b - a) * (c - b) > 0 ? Turn::straight_on : Turn::doubles_back;
  }
}

// Removes straight-on vertices; throws for degenerate outlines and spikes.
void clean(Working_outline& outline) {
  Working_outline distinct{outline.input, outline.points, without_repeats(outline.points)};
  if (distinct.size() < 3)
    throw Invalid_part("the outline has " + std::to_string(distinct.size()) + " distinct vertices; a part needs at least three");
  std::vector<exact::Point> points;
  points.reserve(distinct.size());
  for (std::size_t i = 0; i < distinct.size(); ++i) points.push_back(distinct.point(i));

  // A doubly linked ring: removing a straight-on vertex can make its neighbour
  // straight-on too, so revisit the neighbours of every removal.
  const std::size_t n = points.size();
  std::vector<std::size_t> prev(n), next(n);
  for (std::size_t i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  std::vector<char> removed(n, 0);
  std::vector<std::size_t> pending(n);
  std::iota(pending.rbegin(), pending.rend(), 0);
  std::size_t alive = n;
  while (!pending.empty() && alive >= 3) {
    const std::size_t i = pending.back();
    pending.pop_back();
    if (removed[i]) continue;
    const Turn turn = turn_at(points[prev[i]], points[i], points[next[i]]);
    if (turn == Turn::doubles_back) {
      if (std::all_of(points.begin(), points.end(),
                      [&](const exact::Point& p) { return CGAL::collinear(points[prev[i]], points[i], p); }))
        throw_degenerate(points);
      throw Invalid_part("the outline doubles back on itself at " + vertex_text(distinct.kept[i]) + " " +
                         point_text(distinct.vertex(i)) + ": edges " + std::to_string(distinct.kept[prev[i]]) + "-" +
                         std::to_string(distinct.kept[i]) + " and " + std::to_string(distinct.kept[i]) + "-" +
                         std::to_string(distinct.kept[next[i]]) + " overlap");
    }
    if (turn != Turn::straight_on) continue;
    removed[i] = 1;
    --alive;
    next[prev[i]] = next[i];
    prev[next[i]] = prev[i];
    pending.push_back(prev[i]);
    pending.push_back(next[i]);
  }
  if (alive < 3) throw_degenerate(points);

  outline.kept.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (!removed[i]) outline.kept.push_back(distinct.kept[i]);
}

void check_simple(const Working_outline& outline) {
  const std::size_t n = outline.size();
  std::vector<exact::Point> points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) points.push_back(outline.point(i));
  // CGAL's sweep decides in O(n log n); only a failure pays for the search
  // that names the two edges.
  if (CGAL::is_simple_2(points.begin(), points.end(), exact::Kernel())) return;

  std::vector<std::size_t> by_position(n);
  std::iota(by_position.begin(), by_position.end(), 0);
  std::sort(by_position.begin(), by_position.end(), [&](std::size_t a, std::size_t b) {
    const auto order = CGAL::compare_xy(points[a], points[b]);
    return order == CGAL::SMALLER || (order == CGAL::EQUAL && a < b);
  });
  for (std::size_t k = 1; k < n; ++k) {
    const std::size_t i = by_position[k - 1], j = by_position[k];
    if (points[i] == points[j])
      throw Invalid_part("the outline touches itself: " + vertex_text(outline.kept[j]) + " repeats " +
                         vertex_text(outline.kept[i]) + " " + point_text(outline.vertex(i)));
  }

  // Edges sorted by their smallest x; only edges whose x-ranges overlap can meet.
  struct Edge_box {
    std::size_t edge;
    exact::FT xmin, xmax, ymin, ymax;
  };
  std::vector<Edge_box> boxes;
  boxes.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const exact::Point& a = points[i];
    const exact::Point& b = points[(i + 1) % n];
    boxes.push_back({i, CGAL::min(a.x(), b.x()), CGAL::max(a.x(), b.x()), CGAL::min(a.y(), b.y()), CGAL::max(a.y(), b.y())});
  }
  std::sort(boxes.begin(), boxes.end(), [](const Edge_box& a, const Edge_box& b) { return a.xmin < b.xmin; });
  for (std::size_t p = 0; p < n; ++p) {
    for (std::size_t q = p + 1; q < n && boxes[q].xmin <= boxes[p].xmax; ++q) {
      if (boxes[q].ymin > boxes[p].ymax || boxes[p].ymin > boxes[q].ymax) continue;
      std::size_t i = boxes[p].edge, j = boxes[q].edge;
      if (i > j) std::swap(i, j);
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share a vertex by construction
      const exact::Segment s(points[i], points[(i + 1) % n]), t(points[j], points[(j + 1) % n]);
      if (!CGAL::do_intersect(s, t)) continue;
      for (std::size_t v : {j, (j + 1) % n})
        if (s.has_on(points[v]))
          throw Invalid_part("the outline touches itself: " + vertex_text(outline.kept[v]) + " " +
                             point_text(outline.vertex(v)) + " lies on " + edge_text(outline, i));
      for (std::size_t v : {i, (i + 1) % n})
        if (t.has_on(points[v]))
          throw Invalid_part("the outline touches itself: " + vertex_text(outline.kept[v]) + " " +
                             point_text(outline.vertex(v)) + " lies on " + edge_text(outline, j));
      throw Invalid_part("the outline crosses itself: " + edge_text(outline, i) + " and " + edge_text(outline, j) +
                         " intersect");
    }
  }
  throw Invalid_part("the outline is not a simple polygon");
}

std::string hull_edge_text(const Rational_point& a, const Rational_point& b) {
  return "hull edge from " + point_text(a) + " to " + point_text(b);
}

}  // namespace

Checked_outline check_outline(const std::vector<Rational_point>& input) {
  Checked_outline checked;
  checked.scale = common_scale(input);
  const std::vector<exact::Point> points = kernel_points(input, checked.scale);
  Working_outline outline{input, points, {}};
  clean(outline);
  check_simple(outline);

  // A simple outline turns left at its lowest point exactly when it runs
  // counter-clockwise.
  const std::size_t n = outline.size();
  std::size_t lowest = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (CGAL::compare_yx(outline.point(i), outline.point(lowest)) == CGAL::SMALLER) lowest = i;
  checked.input_was_clockwise =
      CGAL::orientation(outline.point((lowest + n - 1) % n), outline.point(lowest), outline.point((lowest + 1) % n)) ==
      CGAL::RIGHT_TURN;
  if (checked.input_was_clockwise) std::reverse(outline.kept.begin(), outline.kept.end());
  checked.vertices = outline.kept;

  std::vector<exact::Point> kept_points;
  kept_points.reserve(n);
  for (std::size_t i : checked.vertices) kept_points.push_back(points[i]);
  for (std::size_t h : exact::hull_indices(kept_points)) checked.hull.push_back(checked.vertices[h]);
  return checked;
}

void check_center_of_mass(const std::vector<Rational_point>& input, const Checked_outline& checked,
                          const Rational_point& com, bool given) {
  std::vector<exact::Point> hull;
  hull.reserve(checked.hull.size());
  for (std::size_t i : checked.hull) hull.push_back(scaled_point(input[i], checked.scale));
  const exact::Point c = scaled_point(com, checked.scale);
  const Hull_location location = exact::locate_in_convex(hull, c);
  if (location.kind == Hull_location::Kind::inside) return;
  const std::string what = given ? "the center of mass " : "the area centroid ";
  for (std::size_t i : checked.vertices)
    if (input[i] == com)
      throw Invalid_part(what + point_text(com) + " lies exactly on vertex " + std::to_string(i) +
                         "; it must lie strictly inside the convex hull");
  if (location.kind == Hull_location::Kind::on_boundary) {
    const std::size_t i = location.edge;
    throw Invalid_part(what + point_text(com) + " lies on the boundary of the convex hull (" +
                       hull_edge_text(input[checked.hull[i]], input[checked.hull[(i + 1) % hull.size()]]) +
                       "); it must lie strictly inside");
  }
  throw Invalid_part(what + point_text(com) + " lies outside the convex hull of the outline");
}

}  // namespace partfeed
