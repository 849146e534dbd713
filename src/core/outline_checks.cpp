#include "core/outline_checks.h"

#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <numeric>
#include <string>

#include "core/exact_kernel.h"
#include "partfeed/errors.h"

namespace partfeed {

namespace {

std::string point_text(const Rational_point& p) { return "(" + p.x.get_str() + ", " + p.y.get_str() + ")"; }

std::string vertex_text(std::size_t input_index) { return "vertex " + std::to_string(input_index); }

std::string edge_text(const Cleaned_outline& o, std::size_t i) {
  const std::size_t j = (i + 1) % o.vertices.size();
  return "edge " + std::to_string(o.input_indices[i]) + "-" + std::to_string(o.input_indices[j]);
}

// Removes cyclically repeated consecutive vertices.
Cleaned_outline without_repeats(const std::vector<Rational_point>& outline) {
  Cleaned_outline result;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    if (!result.vertices.empty() && result.vertices.back() == outline[i]) continue;
    result.vertices.push_back(outline[i]);
    result.input_indices.push_back(i);
  }
  while (result.vertices.size() > 1 && result.vertices.back() == result.vertices.front()) {
    result.vertices.pop_back();
    result.input_indices.pop_back();
  }
  return result;
}

std::size_t distinct_count(std::vector<Rational_point> points) {
  std::sort(points.begin(), points.end(), [](const Rational_point& a, const Rational_point& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  return static_cast<std::size_t>(std::unique(points.begin(), points.end()) - points.begin());
}

[[noreturn]] void throw_degenerate(const std::vector<Rational_point>& points) {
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

}  // namespace

Cleaned_outline clean_outline(const std::vector<Rational_point>& outline) {
  Cleaned_outline distinct = without_repeats(outline);
  if (distinct.vertices.size() < 3)
    throw Invalid_part("the outline has " + std::to_string(distinct.vertices.size()) +
                       " distinct vertices; a part needs at least three");

  std::vector<exact::Point> points;
  points.reserve(distinct.vertices.size());
  for (const auto& v : distinct.vertices) points.push_back(exact::to_point(v));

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
        throw_degenerate(distinct.vertices);
      throw Invalid_part("the outline doubles back on itself at " + vertex_text(distinct.input_indices[i]) + " " +
                         point_text(distinct.vertices[i]) + ": edges " +
                         std::to_string(distinct.input_indices[prev[i]]) + "-" +
                         std::to_string(distinct.input_indices[i]) + " and " +
                         std::to_string(distinct.input_indices[i]) + "-" +
                         std::to_string(distinct.input_indices[next[i]]) + " overlap");
    }
    if (turn != Turn::straight_on) continue;
    removed[i] = 1;
    --alive;
    next[prev[i]] = next[i];
    prev[next[i]] = prev[i];
    pending.push_back(prev[i]);
    pending.push_back(next[i]);
  }
  if (alive < 3) throw_degenerate(distinct.vertices);

  Cleaned_outline result;
  for (std::size_t i = 0; i < n; ++i)
    if (!removed[i]) {
      result.vertices.push_back(distinct.vertices[i]);
      result.input_indices.push_back(distinct.input_indices[i]);
    }
  return result;
}

void check_simple(const Cleaned_outline& outline) {
  const std::size_t n = outline.vertices.size();
  std::vector<exact::Point> points;
  points.reserve(n);
  for (const auto& v : outline.vertices) points.push_back(exact::to_point(v));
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
      throw Invalid_part("the outline touches itself: " + vertex_text(outline.input_indices[j]) + " repeats " +
                         vertex_text(outline.input_indices[i]) + " " + point_text(outline.vertices[i]));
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
          throw Invalid_part("the outline touches itself: " + vertex_text(outline.input_indices[v]) + " " +
                             point_text(outline.vertices[v]) + " lies on " + edge_text(outline, i));
      for (std::size_t v : {i, (i + 1) % n})
        if (t.has_on(points[v]))
          throw Invalid_part("the outline touches itself: " + vertex_text(outline.input_indices[v]) + " " +
                             point_text(outline.vertices[v]) + " lies on " + edge_text(outline, j));
      throw Invalid_part("the outline crosses itself: " + edge_text(outline, i) + " and " + edge_text(outline, j) +
                         " intersect");
    }
  }
  throw Invalid_part("the outline is not a simple polygon");
}

}  // namespace partfeed
