#include "push_oracle.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace partfeed::test {

namespace {

constexpr double two_pi = 6.283185307179586476925286766559;
constexpr double pi = 3.141592653589793238462643383279;
constexpr double degrees_per_radian = 180.0 / pi;
constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

// Counter-clockwise distance from `from` to `to`, in [0, 2 pi).
double ccw_distance(double from, double to) { return normalized_angle(to - from); }

}  // namespace

double normalized_angle(double theta) {
  double t = std::fmod(theta, two_pi);
  if (t < 0) t += two_pi;
  if (t >= two_pi) t -= two_pi;
  return t;
}

double angle_difference(double a, double b) {
  double d = normalized_angle(a - b);
  if (d > pi) d -= two_pi;
  return d;
}

Push_oracle::Push_oracle(const std::vector<Rational_point>& vertices, const Rational_point& center_of_mass,
                         std::size_t samples) {
  if (samples < 1024 || (samples & (samples - 1)) != 0)
    throw std::invalid_argument("Push_oracle: samples must be a power of two >= 1024");
  if (vertices.size() < 3) throw std::invalid_argument("Push_oracle: fewer than three vertices");
  for (const Rational_point& v : vertices) {
    Vertex w;
    w.exact_x = v.x - center_of_mass.x;
    w.exact_y = v.y - center_of_mass.y;
    w.x = w.exact_x.get_d();
    w.y = w.exact_y.get_d();
    size_ = std::max(size_, std::hypot(w.x, w.y));
    vertices_.push_back(w);
  }

  // 1. Sample r.
  const double width = two_pi / static_cast<double>(samples);
  radius_.resize(samples);
  sample_argmax_.resize(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    const double theta = static_cast<double>(k) * width;
    const std::size_t best = argmax(theta);
    sample_argmax_[k] = best;
    radius_[k] = support(best, theta);
  }

  // 2. Refine the switches of the maximising vertex between samples.
  for (std::size_t k = 0; k < samples; ++k) {
    const std::size_t a = sample_argmax_[k];
    const std::size_t b = sample_argmax_[(k + 1) % samples];
    if (a != b) resolve(a, b, static_cast<double>(k) * width, static_cast<double>(k + 1) * width, 0);
  }
  for (Switch& s : switches_) s.angle = normalized_angle(s.angle);
  std::stable_sort(switches_.begin(), switches_.end(),
                   [](const Switch& p, const Switch& q) { return p.angle < q.angle; });
  // Switches at one angle through a vertex that only ties there (a vertex on
  // a hull edge, chosen at a sample that hit the edge's normal) are one switch.
  bool merged = true;
  while (merged && switches_.size() >= 2) {
    merged = false;
    for (std::size_t i = 0; i < switches_.size(); ++i) {
      const std::size_t j = (i + 1) % switches_.size();
      const double gap = ccw_distance(switches_[i].angle, switches_[j].angle);
      if (gap < 1e-13 && switches_[i].to == switches_[j].from) {
        const std::size_t middle = switches_[i].to;
        const double theta = switches_[i].angle;
        if (support(middle, theta) > support(switches_[i].from, theta) + 1e-12 * size_) consistent_ = false;
        switches_[i].to = switches_[j].to;
        switches_.erase(switches_.begin() + static_cast<std::ptrdiff_t>(j));
        if (switches_.size() >= 1) {
          const std::size_t at = j < i ? i - 1 : i;
          if (switches_[at].from == switches_[at].to)
            switches_.erase(switches_.begin() + static_cast<std::ptrdiff_t>(at));
        }
        merged = true;
        break;
      }
    }
  }
  if (switches_.size() < 2) {
    consistent_ = false;
    return;
  }
  for (std::size_t i = 0; i < switches_.size(); ++i)
    if (switches_[i].to != switches_[(i + 1) % switches_.size()].from) consistent_ = false;

  // 3. Extrema: a switch where r turns from decreasing to increasing is a
  // minimum; a piece whose vertex direction lies inside it holds a maximum.
  struct Extremum {
    double angle;
    bool is_minimum;
    double value;
  };
  std::vector<Extremum> extrema;
  smallest_slope_ = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < switches_.size(); ++i) {
    const Switch& s = switches_[i];
    const double left = slope(s.from, s.angle);
    const double right = slope(s.to, s.angle);
    smallest_slope_ = std::min(smallest_slope_, std::min(std::fabs(left), std::fabs(right)) / size_);
    if (left < 0 && right > 0) extrema.push_back({s.angle, true, support(s.from, s.angle)});
    const Switch& next = switches_[(i + 1) % switches_.size()];
    const std::size_t v = s.to;
    if (slope(v, s.angle) > 0 && slope(v, next.angle) < 0) {
      const double peak = std::atan2(vertices_[v].y, vertices_[v].x);
      const double extent = ccw_distance(s.angle, next.angle);
      double offset = ccw_distance(s.angle, peak);
      if (offset > extent) {  // rounding: the peak sits on a switch
        consistent_ = false;
        offset = std::fabs(angle_difference(peak, s.angle)) < std::fabs(angle_difference(peak, next.angle)) ? 0 : extent;
      }
      extrema.push_back({normalized_angle(s.angle + offset), false, support(v, peak)});
    }
  }
  std::stable_sort(extrema.begin(), extrema.end(),
                   [](const Extremum& p, const Extremum& q) { return p.angle < q.angle; });
  smallest_gap_ = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < extrema.size(); ++i) {
    const Extremum& e = extrema[i];
    const Extremum& f = extrema[(i + 1) % extrema.size()];
    if (e.is_minimum == f.is_minimum) consistent_ = false;
    smallest_gap_ = std::min(smallest_gap_, extrema.size() == 1 ? two_pi : ccw_distance(e.angle, f.angle));
  }
  for (std::size_t i = 0; i < extrema.size(); ++i) {
    if (!extrema[i].is_minimum) continue;
    minima_.push_back(extrema[i].angle);
    minimum_radii_.push_back(extrema[i].value);
    // The maximum before it (cyclically).
    std::size_t j = (i + extrema.size() - 1) % extrema.size();
    maxima_.push_back(extrema[j].angle);
  }
  if (minima_.empty() || minima_.size() * 2 != extrema.size()) consistent_ = false;

  // 4. Sampled descent: each sample steps to its lower neighbour while r
  // decreases.
  std::vector<std::size_t> step(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    const std::size_t prev = (k + samples - 1) % samples;
    const std::size_t next = (k + 1) % samples;
    std::size_t to = k;
    if (radius_[prev] < radius_[k] && radius_[prev] <= radius_[next])
      to = prev;
    else if (radius_[next] < radius_[k])
      to = next;
    step[k] = to;
  }
  sample_destination_.assign(samples, none);
  std::vector<std::size_t> path;
  for (std::size_t k = 0; k < samples; ++k) {
    std::size_t at = k;
    path.clear();
    while (sample_destination_[at] == none && step[at] != at) {
      path.push_back(at);
      at = step[at];
    }
    const std::size_t destination = sample_destination_[at] == none ? at : sample_destination_[at];
    sample_destination_[at] = destination;
    for (std::size_t p : path) sample_destination_[p] = destination;
  }
  sample_minimum_.assign(samples, none);
  sampled_probability_.assign(minima_.size(), 0.0);
  std::vector<std::size_t> count(minima_.size(), 0);
  for (std::size_t k = 0; k < samples; ++k) {
    const std::size_t d = sample_destination_[k];
    if (sample_minimum_[d] == none && !minima_.empty()) {
      // Match the discrete minimum with the nearest refined one.
      const double theta = static_cast<double>(d) * width;
      std::size_t best = 0;
      for (std::size_t j = 1; j < minima_.size(); ++j)
        if (std::fabs(angle_difference(minima_[j], theta)) < std::fabs(angle_difference(minima_[best], theta)))
          best = j;
      if (std::fabs(angle_difference(minima_[best], theta)) > 2 * width) consistent_ = false;
      sample_minimum_[d] = best;
    }
    if (sample_minimum_[d] != none) ++count[sample_minimum_[d]];
  }
  for (std::size_t j = 0; j < minima_.size(); ++j)
    sampled_probability_[j] = static_cast<double>(count[j]) / static_cast<double>(samples);
}

std::size_t Push_oracle::argmax(double theta) const {
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  std::size_t best = 0;
  double best_value = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const double value = vertices_[i].x * c + vertices_[i].y * s;
    if (value > best_value) {
      best_value = value;
      best = i;
    }
  }
  return best;
}

double Push_oracle::support(std::size_t vertex, double theta) const {
  return vertices_[vertex].x * std::cos(theta) + vertices_[vertex].y * std::sin(theta);
}

double Push_oracle::slope(std::size_t vertex, double theta) const {
  return -vertices_[vertex].x * std::sin(theta) + vertices_[vertex].y * std::cos(theta);
}

double Push_oracle::radius(double theta) const { return support(argmax(theta), theta); }

double Push_oracle::sample_width() const { return two_pi / static_cast<double>(radius_.size()); }

double Push_oracle::switch_angle(std::size_t from, std::size_t to) const {
  // <to - from, u(theta)> crosses zero upward where u is (d_y, -d_x).
  const Rational dx = vertices_[to].exact_x - vertices_[from].exact_x;
  const Rational dy = vertices_[to].exact_y - vertices_[from].exact_y;
  return std::atan2(-dx.get_d(), dy.get_d());
}

void Push_oracle::resolve(std::size_t from, std::size_t to, double lo, double hi, int depth) {
  const double slack = 2 * sample_width();
  const double theta = lo + angle_difference(switch_angle(from, to), lo);
  if (theta < lo - slack || theta > hi + slack) consistent_ = false;
  const std::size_t middle = argmax(theta);
  if (middle != from && middle != to && depth < 64 &&
      support(middle, theta) > support(from, theta) + 1e-12 * size_) {
    resolve(from, middle, lo, theta, depth + 1);
    resolve(middle, to, theta, hi, depth + 1);
    return;
  }
  switches_.push_back({theta, from, to});
}

std::vector<double> Push_oracle::refined_probabilities() const {
  std::vector<double> p;
  const std::size_t n = maxima_.size();
  for (std::size_t j = 0; j < n; ++j) {
    const double w = n == 1 ? two_pi : ccw_distance(maxima_[j], maxima_[(j + 1) % n]);
    p.push_back(w / two_pi);
  }
  return p;
}

std::size_t Push_oracle::descend(double theta) const {
  const double width = sample_width();
  const auto k = static_cast<std::size_t>(std::llround(normalized_angle(theta) / width)) % radius_.size();
  return sample_minimum_[sample_destination_[k]];
}

std::size_t Push_oracle::refined_basin(double theta) const {
  const std::size_t n = maxima_.size();
  for (std::size_t j = 0; j < n; ++j) {
    const double extent = n == 1 ? two_pi : ccw_distance(maxima_[j], maxima_[(j + 1) % n]);
    if (ccw_distance(maxima_[j], theta) < extent) return j;
  }
  return none;
}

double Push_oracle::distance_to_maximum(double theta) const {
  double best = std::numeric_limits<double>::infinity();
  for (double m : maxima_) best = std::min(best, std::fabs(angle_difference(theta, m)));
  return best;
}

bool Push_oracle::well_conditioned(double min_gap_samples) const {
  return consistent_ && smallest_gap_ >= min_gap_samples * sample_width() && smallest_slope_ > 1e-9;
}

int Push_oracle::symmetry_order(double tolerance_degrees, std::vector<double>* deviation_degrees) const {
  const std::size_t n = minima_.size();
  if (deviation_degrees) deviation_degrees->assign(n + 1, std::numeric_limits<double>::infinity());
  int order = 1;
  for (std::size_t k = 1; k <= n; ++k) {
    if (n % k != 0) continue;
    const double turn = two_pi / static_cast<double>(k);
    const std::size_t shift = n / k;
    double worst = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t i = (j + shift) % n;
      worst = std::max(worst, std::fabs(angle_difference(minima_[i], minima_[j] + turn)));
      worst = std::max(worst, std::fabs(angle_difference(maxima_[i], maxima_[j] + turn)));
    }
    const double worst_degrees = worst * degrees_per_radian;
    if (deviation_degrees) (*deviation_degrees)[k] = worst_degrees;
    if (worst_degrees <= tolerance_degrees) order = static_cast<int>(k);
  }
  return order;
}

std::string Push_oracle::describe() const {
  std::ostringstream out;
  out.precision(12);
  out << "oracle: " << minima_.size() << " minima, samples " << radius_.size()
      << (consistent_ ? "" : ", INCONSISTENT") << ", smallest extremum gap " << smallest_gap_ * degrees_per_radian
      << " deg (" << smallest_gap_ / sample_width() << " samples), smallest relative switch slope "
      << smallest_slope_ << "\n";
  const std::vector<double> refined = refined_probabilities();
  for (std::size_t j = 0; j < minima_.size(); ++j)
    out << "  min " << j << ": " << minima_[j] * degrees_per_radian << " deg, r " << minimum_radii_[j]
        << ", basin from max " << maxima_[j] * degrees_per_radian << " deg, p " << refined[j] << " (sampled "
        << sampled_probability_[j] << ")\n";
  return out.str();
}

}  // namespace partfeed::test
