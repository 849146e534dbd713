#include "fence_oracle.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "support/random_parts.h"

namespace partfeed::test {

namespace {

constexpr double pi = 3.141592653589793238462643383279;
constexpr double degrees_per_radian = 180.0 / pi;

Rational dot(const Rational_point& a, const Rational_point& b) { return a.x * b.x + a.y * b.y; }
Rational cross(const Rational_point& a, const Rational_point& b) { return a.x * b.y - a.y * b.x; }
Rational_point minus(const Rational_point& a, const Rational_point& b) { return {a.x - b.x, a.y - b.y}; }

// Angle of an exact vector, rounded once per coordinate, in [0, 360).
double angle_degrees(const Rational_point& v) {
  return normalized_degrees(std::atan2(v.y.get_d(), v.x.get_d()) * degrees_per_radian);
}

// Index of the last element <= x in a sorted cyclic list (wrapping to the
// last element when x precedes them all).
std::size_t cyclic_floor(const std::vector<double>& sorted, double x) {
  auto it = std::upper_bound(sorted.begin(), sorted.end(), x);
  if (it == sorted.begin()) return sorted.size() - 1;
  return static_cast<std::size_t>(it - sorted.begin()) - 1;
}

}  // namespace

double normalized_degrees(double degrees) {
  double r = std::fmod(degrees, 360.0);
  if (r < 0) r += 360.0;
  if (r >= 360.0) r -= 360.0;
  return r;
}

double circular_distance_degrees(double a, double b) {
  double d = std::fabs(normalized_degrees(a - b));
  return std::min(d, 360.0 - d);
}

Numeric_push::Numeric_push(const std::vector<Rational_point>& outline, const Rational_point& center_of_mass,
                           double symmetry_tolerance_degrees) {
  std::vector<Rational_point> hull = simple_convex_hull(outline);
  const std::size_t n = hull.size();
  if (n < 3) throw std::invalid_argument("Numeric_push: degenerate hull");
  std::vector<Rational_point> q(n);
  for (std::size_t i = 0; i < n; ++i) {
    q[i] = minus(hull[i], center_of_mass);
    hull_x_.push_back(q[i].x.get_d());
    hull_y_.push_back(q[i].y.get_d());
  }
  // Edge i runs from q[i] to q[i + 1]; outward normal (e_y, -e_x).
  std::vector<Rational_point> normal(n);
  for (std::size_t i = 0; i < n; ++i) {
    Rational_point e = minus(q[(i + 1) % n], q[i]);
    normal[i] = {e.y, -e.x};
    Rational_point from_a = {-q[i].x, -q[i].y};
    Rational_point from_b = {-q[(i + 1) % n].x, -q[(i + 1) % n].y};
    // Foot of the perpendicular from C (the origin) strictly inside the edge.
    if (sgn(dot(from_a, e)) > 0 && sgn(dot(from_b, e)) < 0) stable_.push_back(angle_degrees(normal[i]));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Rational_point& before = normal[(i + n - 1) % n];
    const Rational_point& after = normal[i];
    if (sgn(cross(before, q[i])) > 0 && sgn(cross(q[i], after)) > 0) maxima_.push_back(angle_degrees(q[i]));
  }
  std::sort(stable_.begin(), stable_.end());
  std::sort(maxima_.begin(), maxima_.end());
  if (stable_.empty() || stable_.size() != maxima_.size())
    throw std::logic_error("Numeric_push: minima and maxima do not alternate");
  const std::size_t m = stable_.size();
  begin_.assign(m, 0);
  end_.assign(m, 0);
  basin_of_max_.assign(m, 0);
  for (std::size_t j = 0; j < m; ++j) {
    std::size_t k = cyclic_floor(maxima_, stable_[j]);
    begin_[j] = maxima_[k];
    end_[j] = maxima_[(k + 1) % m];
    basin_of_max_[k] = j;
  }
  // Check alternation: every maximum begins exactly one basin.
  {
    std::vector<std::size_t> seen = basin_of_max_;
    std::sort(seen.begin(), seen.end());
    for (std::size_t j = 0; j < m; ++j)
      if (seen[j] != j) throw std::logic_error("Numeric_push: minima and maxima do not alternate");
  }
  // Symmetry: largest k dividing m with stable and basin begins shifted by
  // m / k indices equal to the originals plus 360 / k.
  for (std::size_t k = m; k >= 1; --k) {
    if (m % k) continue;
    const std::size_t d = m / k;
    const double turn = 360.0 / static_cast<double>(k);
    bool ok = true;
    for (std::size_t j = 0; j < m && ok; ++j) {
      std::size_t jj = (j + d) % m;
      if (circular_distance_degrees(stable_[jj], stable_[j] + turn) > symmetry_tolerance_degrees) ok = false;
      if (circular_distance_degrees(begin_[jj], begin_[j] + turn) > symmetry_tolerance_degrees) ok = false;
    }
    if (ok) {
      symmetry_order_ = static_cast<int>(k);
      break;
    }
  }
}

std::size_t Numeric_push::push_index(double theta_degrees) const {
  return basin_of_max_[cyclic_floor(maxima_, normalized_degrees(theta_degrees))];
}

double Numeric_push::distance_to_boundary(double theta_degrees) const {
  double best = 360;
  for (double m : maxima_) best = std::min(best, circular_distance_degrees(m, theta_degrees));
  return best;
}

double Numeric_push::radius(double theta_degrees) const {
  const double a = theta_degrees / degrees_per_radian;
  const double c = std::cos(a), s = std::sin(a);
  double best = -1e300;
  for (std::size_t i = 0; i < hull_x_.size(); ++i) best = std::max(best, hull_x_[i] * c + hull_y_[i] * s);
  return best;
}

std::vector<double> Numeric_push::sampled_minima_degrees(std::size_t samples) const {
  std::vector<double> r(samples);
  const double step = 360.0 / static_cast<double>(samples);
  for (std::size_t i = 0; i < samples; ++i) r[i] = radius(step * static_cast<double>(i));
  std::vector<double> minima;
  for (std::size_t i = 0; i < samples; ++i) {
    double prev = r[(i + samples - 1) % samples], next = r[(i + 1) % samples];
    if (r[i] < prev && r[i] <= next) minima.push_back(step * static_cast<double>(i));
  }
  return minima;
}

bool Numeric_push::equivalent(std::size_t i, std::size_t j) const {
  const std::size_t period = stable_.size() / static_cast<std::size_t>(symmetry_order_);
  return (i + stable_.size() - j) % period == 0;
}

std::string Numeric_push::describe() const {
  std::ostringstream out;
  out.precision(10);
  out << "numeric push function: " << stable_.size() << " stable orientations, symmetry " << symmetry_order_ << "\n";
  for (std::size_t j = 0; j < stable_.size(); ++j)
    out << "  " << j + 1 << ": normal " << stable_[j] << " basin [" << begin_[j] << ", " << end_[j] << ")\n";
  return out.str();
}

double exit_degrees(Wall wall) { return wall == Wall::right ? 180.0 : 0.0; }

Wall wall_of_push(double psi_degrees) {
  double p = normalized_degrees(psi_degrees);
  if (p > 270.0 && p < 360.0) return Wall::left;
  if (p > 180.0 && p < 270.0) return Wall::right;
  return Wall::none;
}

std::vector<double> grid_push_directions(Wall wall, const Grid_oracle_options& options) {
  std::vector<double> out;
  const double g = options.grid_step_degrees;
  const double eps = 1e-9;
  const double lower = std::max(options.min_fence_angle_degrees,
                                std::atan(options.fence_friction) * degrees_per_radian);
  const double upper = std::min(options.max_fence_angle_degrees, 90.0);
  for (long k = 1;; ++k) {
    const double f = g * static_cast<double>(k);
    if (f >= upper - eps) break;
    if (f <= lower + eps) continue;
    out.push_back(wall == Wall::left ? 270.0 + f : 270.0 - f);
  }
  return out;
}

Grid_design grid_fence_search(const Numeric_push& push, const Grid_oracle_options& options) {
  const std::size_t n = push.size();
  if (n > 62) throw std::invalid_argument("grid_fence_search: too many stable orientations");
  const std::vector<double>& stable = push.stable_degrees();
  const std::uint64_t all = (n == 64) ? ~std::uint64_t{0} : ((std::uint64_t{1} << n) - 1);

  auto single_class = [&](std::uint64_t mask) {
    std::size_t first = n;
    for (std::size_t j = 0; j < n; ++j) {
      if (!(mask >> j & 1)) continue;
      if (first == n) first = j;
      else if (!push.equivalent(first, j)) return false;
    }
    return first != n;
  };

  // Moves: (from wall, push direction, to wall, turn) and the destination of
  // each stable orientation under the turn (n if too close to a boundary).
  struct Move {
    double psi;
    Wall to;
    std::vector<std::size_t> destination;
  };
  auto make_move = [&](double psi, Wall to, double turn) {
    Move m{psi, to, std::vector<std::size_t>(n)};
    for (std::size_t j = 0; j < n; ++j) {
      const double theta = stable[j] + turn;
      m.destination[j] = push.distance_to_boundary(theta) > options.boundary_epsilon_degrees ? push.push_index(theta) : n;
    }
    return m;
  };
  // moves[w] for w = left (0), right (1), none (2).
  std::vector<Move> moves[3];
  auto wall_slot = [](Wall w) { return w == Wall::left ? 0 : w == Wall::right ? 1 : 2; };
  std::vector<Wall> start_walls;
  if (options.mode == Oracle_mode::fences) {
    for (Wall from : {Wall::left, Wall::right})
      for (Wall to : {Wall::left, Wall::right})
        for (double psi : grid_push_directions(to, options))
          moves[wall_slot(from)].push_back(make_move(psi, to, psi - exit_degrees(from)));
    for (Wall w : {Wall::left, Wall::right})
      if (!grid_push_directions(w, options).empty()) start_walls.push_back(w);
  } else {
    const long count = std::lround(360.0 / options.grid_step_degrees);
    for (long k = 0; k < count; ++k) {
      const double turn = options.grid_step_degrees * static_cast<double>(k);
      moves[2].push_back(make_move(turn, Wall::none, turn));
    }
    start_walls.push_back(Wall::none);
  }

  struct Parent {
    std::uint64_t key;
    double psi;  // push direction (fences) or turn (push plan) into this state
    std::size_t depth;
  };
  auto key_of = [&](std::uint64_t mask, Wall w) { return mask * 4 + static_cast<std::uint64_t>(wall_slot(w)); };
  std::unordered_map<std::uint64_t, Parent> parent;
  std::deque<std::uint64_t> queue;
  Grid_design result;

  auto finish = [&](std::uint64_t key) {
    std::vector<double> psi;
    std::vector<Wall> walls;
    const Wall slot_wall[3] = {Wall::left, Wall::right, Wall::none};
    std::uint64_t k = key;
    while (true) {
      const Parent& p = parent.at(k);
      walls.push_back(slot_wall[k & 3]);
      psi.push_back(p.psi);
      if (p.depth == 1) break;
      k = p.key;
    }
    std::reverse(psi.begin(), psi.end());
    std::reverse(walls.begin(), walls.end());
    if (options.mode == Oracle_mode::push_plan) {
      // psi[0] is free; later entries are turns relative to the previous push.
      psi[0] = 0;
      for (std::size_t i = 1; i < psi.size(); ++i) psi[i] = normalized_degrees(psi[i - 1] + psi[i]);
    } else {
      // First fence: any grid direction of its wall.
      std::vector<double> first = grid_push_directions(walls[0], options);
      psi[0] = first[first.size() / 2];
    }
    result.found = true;
    result.fence_count = psi.size();
    result.push_directions_degrees = psi;
    result.walls = walls;
    result.states_visited = parent.size();
  };

  for (Wall w : start_walls) {
    std::uint64_t key = key_of(all, w);
    parent.emplace(key, Parent{0, 0, 1});
    if (single_class(all)) {
      finish(key);
      return result;
    }
    queue.push_back(key);
  }
  while (!queue.empty()) {
    const std::uint64_t key = queue.front();
    queue.pop_front();
    const std::size_t depth = parent.at(key).depth;
    if (depth >= options.max_fences) continue;
    const std::uint64_t mask = key >> 2;
    for (const Move& m : moves[key & 3]) {
      std::uint64_t next = 0;
      bool robust = true;
      for (std::size_t j = 0; j < n && robust; ++j) {
        if (!(mask >> j & 1)) continue;
        if (m.destination[j] == n) robust = false;
        else next |= std::uint64_t{1} << m.destination[j];
      }
      if (!robust) continue;
      const std::uint64_t next_key = key_of(next, m.to);
      if (parent.count(next_key)) continue;
      parent.emplace(next_key, Parent{key, m.psi, depth + 1});
      if (single_class(next)) {
        finish(next_key);
        return result;
      }
      queue.push_back(next_key);
    }
  }
  result.states_visited = parent.size();
  result.exhausted = true;
  return result;
}

}  // namespace partfeed::test
