#include "partfeed/convex_hull.h"

#include <algorithm>
#include <numeric>

#include "core/hull_kernel.h"

namespace partfeed {

namespace exact {

// Andrew's monotone chain over indices, so that callers copy their own exact
// coordinates instead of converting back from the kernel.
std::vector<std::size_t> hull_indices(const std::vector<Point>& points) {
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  // stable_sort: std::sort degrades to heapsort on outlines already sorted
  // around an ellipse, at five times the comparisons.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return CGAL::compare_xy(points[a], points[b]) == CGAL::SMALLER;
  });
  order.erase(std::unique(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return points[a] == points[b]; }),
              order.end());
  if (order.size() < 3) return order;

  std::vector<std::size_t> chain(2 * order.size());
  std::size_t k = 0;
  auto keep_left_turns = [&](std::size_t point, std::size_t floor) {
    while (k >= floor + 2 && CGAL::orientation(points[chain[k - 2]], points[chain[k - 1]], points[point]) != CGAL::LEFT_TURN)
      --k;
    chain[k++] = point;
  };
  for (std::size_t i : order) keep_left_turns(i, 0);  // lower hull
  const std::size_t lower_size = k - 1;
  for (std::size_t j = order.size() - 1; j-- > 0;) keep_left_turns(order[j], lower_size);  // upper hull
  chain.resize(k - 1);  // the last point repeats the first
  if (chain.size() < 3) return {order.front(), order.back()};  // all points collinear

  auto lowest = std::min_element(chain.begin(), chain.end(), [&](std::size_t a, std::size_t b) {
    return CGAL::compare_yx(points[a], points[b]) == CGAL::SMALLER;
  });
  std::rotate(chain.begin(), lowest, chain.end());
  return chain;
}

Hull_location locate_in_convex(const std::vector<Point>& hull, const Point& p) {
  const std::size_t n = hull.size();
  if (n < 3) return {Hull_location::Kind::outside};
  Hull_location result{Hull_location::Kind::inside};
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = hull[i];
    const Point& b = hull[(i + 1) % n];
    switch (CGAL::orientation(a, b, p)) {
      case CGAL::RIGHT_TURN:
        return {Hull_location::Kind::outside};
      case CGAL::COLLINEAR:
        // On this edge's line and left of the edges so far: on the boundary
        // if between the end points, else outside the convex polygon.
        if (!Segment(a, b).has_on(p)) return {Hull_location::Kind::outside};
        result = {Hull_location::Kind::on_boundary, i};
        break;
      default:
        break;
    }
  }
  return result;
}

}  // namespace exact

namespace {

std::vector<exact::Point> kernel_points(const std::vector<Rational_point>& points) {
  std::vector<exact::Point> result;
  result.reserve(points.size());
  for (const auto& p : points) result.push_back(exact::to_point(p));
  return result;
}

}  // namespace

std::vector<Rational_point> convex_hull(const std::vector<Rational_point>& points) {
  std::vector<Rational_point> hull;
  const std::vector<std::size_t> indices = exact::hull_indices(kernel_points(points));
  hull.reserve(indices.size());
  for (std::size_t i : indices) hull.push_back(points[i]);
  return hull;
}

Hull_location locate_in_convex(const std::vector<Rational_point>& hull, const Rational_point& point) {
  return exact::locate_in_convex(kernel_points(hull), exact::to_point(point));
}

}  // namespace partfeed
