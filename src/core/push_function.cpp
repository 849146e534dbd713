#include "partfeed/push_function.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "partfeed/errors.h"

#include "core/exact_kernel.h"

namespace partfeed {

namespace {

// Counter-clockwise angle from a to b in degrees, in [0, 360).
double ccw_degrees(const Direction& a, const Direction& b) { return (b - a).degrees(); }

struct Feature {
  bool is_maximum;
  Direction direction;
  std::size_t hull_index;  // the edge's first vertex, or the vertex
};

}  // namespace

Push_function::Push_function(const Part& part, double symmetry_tolerance_degrees)
    : center_of_mass_(part.center_of_mass()), hull_(part.hull()) {
  const std::size_t h = hull_.size();
  const exact::Point c = exact::to_point(center_of_mass_);
  std::vector<exact::Point> p;
  p.reserve(h);
  for (const auto& v : hull_) p.push_back(exact::to_point(v));

  // Walk the hull counter-clockwise: the normal of edge i, then the normal
  // cone of vertex i + 1. Minima (stable edges) and maxima alternate.
  std::vector<Feature> features;
  for (std::size_t i = 0; i < h; ++i) {
    const exact::Point& a = p[i];
    const exact::Point& b = p[(i + 1) % h];
    const exact::Point& next = p[(i + 2) % h];
    const exact::Vector e = b - a;
    const exact::FT foot = (c - a) * e;  // the foot of the perpendicular from C lies strictly inside e
    if (CGAL::is_positive(foot) && foot < e * e)
      features.push_back({false, exact::make_direction(exact::Vector(e.y(), -e.x())), i});
    const exact::Vector to_vertex = b - c;
    if (CGAL::is_positive(to_vertex * e) && CGAL::is_negative(to_vertex * (next - b)))
      features.push_back({true, exact::make_direction(to_vertex), (i + 1) % h});
  }

  std::vector<std::size_t> minima;
  for (std::size_t f = 0; f < features.size(); ++f)
    if (!features[f].is_maximum) minima.push_back(f);
  if (minima.empty() || 2 * minima.size() != features.size())
    throw std::logic_error("push function: minima and maxima do not alternate");

  const std::size_t count = features.size();
  for (std::size_t f : minima) {
    const Feature& before = features[(f + count - 1) % count];
    const Feature& after = features[(f + 1) % count];
    Stable_orientation s;
    s.contact_normal = features[f].direction;
    s.edge_begin = hull_[features[f].hull_index];
    s.edge_end = hull_[(features[f].hull_index + 1) % h];
    s.basin = minima.size() == 1 ? Arc::full_circle(before.direction) : Arc(before.direction, after.direction);
    const double width = minima.size() == 1 ? 360.0 : ccw_degrees(before.direction, after.direction);
    s.probability = width / 360.0;
    s.margin_cw_degrees = ccw_degrees(before.direction, s.contact_normal);
    s.margin_ccw_degrees = minima.size() == 1 ? 360.0 - s.margin_cw_degrees : ccw_degrees(s.contact_normal, after.direction);
    const double ex = Rational(s.edge_end.x - s.edge_begin.x).get_d();
    const double ey = Rational(s.edge_end.y - s.edge_begin.y).get_d();
    const double cross = Rational((s.edge_begin.x - center_of_mass_.x) * (s.edge_end.y - s.edge_begin.y) -
                                  (s.edge_begin.y - center_of_mass_.y) * (s.edge_end.x - s.edge_begin.x))
                             .get_d();
    s.radius = std::abs(cross) / std::hypot(ex, ey);
    stable_.push_back(std::move(s));
  }

  // Number from 1 by increasing angle in [0, 360): the walk is already in
  // counter-clockwise order, so rotate it to start at the smallest angle.
  auto first = std::min_element(stable_.begin(), stable_.end(), [](const Stable_orientation& a, const Stable_orientation& b) {
    return a.contact_normal < b.contact_normal;
  });
  std::rotate(stable_.begin(), first, stable_.end());
  for (std::size_t i = 0; i < stable_.size(); ++i) stable_[i].index = static_cast<int>(i + 1);

  find_symmetry(symmetry_tolerance_degrees);
}

void Push_function::find_symmetry(double tolerance_degrees) {
  if (!(tolerance_degrees >= 0) || tolerance_degrees >= 1)
    throw Invalid_option("the symmetry tolerance must lie in [0, 1) degrees");
  symmetry_tolerance_degrees_ = tolerance_degrees;
  const std::size_t n = stable_.size();
  for (std::size_t k = n; k >= 2; --k) {
    if (n % k != 0) continue;
    const std::size_t shift = n / k;
    const double period = 360.0 / static_cast<double>(k);
    bool approximate = true;
    for (std::size_t j = 0; j < n && approximate; ++j) {
      const auto& a = stable_[j];
      const auto& b = stable_[(j + shift) % n];
      for (double turned : {ccw_degrees(a.contact_normal, b.contact_normal), ccw_degrees(a.basin.begin(), b.basin.begin())})
        if (std::abs(turned - period) > tolerance_degrees) approximate = false;
    }
    if (!approximate) continue;
    symmetry_order_ = static_cast<int>(k);
    // Only half and quarter turns map rational directions to rational ones.
    symmetry_is_exact_ = false;
    if (k == 2 || k == 4) {
      symmetry_is_exact_ = true;
      for (std::size_t j = 0; j < n && symmetry_is_exact_; ++j) {
        const auto& a = stable_[j];
        const auto& b = stable_[(j + shift) % n];
        auto turn = [k](const Direction& d) { return k == 2 ? d.opposite() : d.quarter_turn(); };
        symmetry_is_exact_ = turn(a.contact_normal) == b.contact_normal && turn(a.basin.begin()) == b.basin.begin();
      }
    }
    return;
  }
}

std::size_t Push_function::basin_index(const Direction& theta) const {
  const std::size_t n = stable_.size();
  if (n == 1) return 0;
  // Basins are numbered by their stable orientation, so their beginnings are
  // sorted except that the first may wrap past 0 degrees.
  const std::size_t rotation = maximum(0) < maximum(n - 1) ? 0 : 1;
  auto begin_of = [&](std::size_t k) -> const Direction& { return maximum((k + rotation) % n); };
  // Largest k with begin_of(k) <= theta; none means theta precedes every
  // beginning and belongs to the last basin in angle order.
  std::size_t lo = 0, hi = n;
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (begin_of(mid) <= theta)
      lo = mid + 1;
    else
      hi = mid;
  }
  const std::size_t k = lo == 0 ? n - 1 : lo - 1;
  return (k + rotation) % n;
}

std::vector<std::size_t> Push_function::image_indices(const Arc& arc) const {
  const std::size_t n = stable_.size();
  const std::size_t first = basin_index(arc.begin());
  std::size_t count;
  if (arc.is_full_circle()) {
    count = n;
  } else if (arc.begin() == arc.end()) {
    count = arc.ends() == Arc::Ends::closed ? 1 : n;
  } else {
    const Direction& next_maximum = maximum((first + 1) % n);
    const bool within_first_basin =
        n == 1 || Direction::is_strictly_between(arc.begin(), arc.end(), next_maximum) ||
        (arc.end() == next_maximum && arc.ends() != Arc::Ends::closed);
    if (within_first_basin) {
      count = 1;
    } else {
      std::size_t last = basin_index(arc.end());
      if (arc.ends() != Arc::Ends::closed && arc.end() == maximum(last)) last = (last + n - 1) % n;
      count = (last + n - first) % n + 1;
      if (last == first) count = n;  // the arc wraps around into its first basin again
    }
  }
  std::vector<std::size_t> indices;
  indices.reserve(count);
  for (std::size_t i = 0; i < count; ++i) indices.push_back((first + i) % n);
  return indices;
}

Arc Push_function::image(const Arc& arc) const {
  const std::vector<std::size_t> indices = image_indices(arc);
  return Arc(stable_[indices.front()].contact_normal, stable_[indices.back()].contact_normal, Arc::Ends::closed);
}

double Push_function::radius(double theta_radians) const {
  const double ux = std::cos(theta_radians), uy = std::sin(theta_radians);
  const double cx = center_of_mass_.x.get_d(), cy = center_of_mass_.y.get_d();
  double best = -HUGE_VAL;
  for (const auto& v : hull_) best = std::max(best, (v.x.get_d() - cx) * ux + (v.y.get_d() - cy) * uy);
  return best;
}

}  // namespace partfeed
