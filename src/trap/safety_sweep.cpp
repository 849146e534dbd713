// Brute-force safety checker for guillotine traps; see safety_sweep.h for the
// model, the bounds and their guarantees.

#include "trap/safety_sweep.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

namespace partfeed::trap_check {

namespace {

using Vec = std::array<double, 2>;
using Pair = std::array<double, 2>;  // (L, R): the ends of a support segment behind and ahead of C

constexpr double pi = 3.14159265358979323846;
constexpr double vertex_direction_gap = 1e-9;       // evenly spaced lines this close to a vertex line are dropped
constexpr double relative_length_tolerance = 1e-12; // of the part's size
constexpr double angle_tolerance = 1e-12;           // radians
constexpr double bisection_relative_tolerance = 1e-10;
constexpr double refinement_min_width = 1e-11;      // radians
constexpr double critical_placement_offset = 1e-9;  // of the part's size: passes_trap's placements beyond each L
constexpr int max_resolution = 10'000'000;
constexpr int screen_stride = 25;                  // passes_trap screens every 25th evenly spaced placement
constexpr double extent_room = 1e-11;               // of the part's size: reaches' rounding beyond the extents
constexpr std::size_t screen_size_limit = 32;      // placements few enough to count one by one
constexpr double infinity = std::numeric_limits<double>::infinity();

double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1]; }
double cross(const Vec& a, const Vec& b) { return a[0] * b[1] - a[1] * b[0]; }
double norm(const Vec& a) {
  const double s = a[0] * a[0] + a[1] * a[1];
  return s > 1e-300 && s < 1e300 ? std::sqrt(s) : std::hypot(a[0], a[1]);  // hypot only where squares over/underflow
}
Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1]}; }
Vec neg(const Vec& a) { return {-a[0], -a[1]}; }
Vec unit_at(double angle) { return {std::cos(angle), std::sin(angle)}; }
bool within(const Vec& p, double radius) {  // |p| <= radius
  return std::abs(p[0]) <= radius && std::abs(p[1]) <= radius && norm(p) <= radius;
}

void validate(const Outline& outline) {
  if (outline.vertices.size() < 3) throw std::invalid_argument("trap_check: an outline needs at least 3 vertices");
  double scale = 0.0;
  for (const Vec& v : outline.vertices) {
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]))
      throw std::invalid_argument("trap_check: outline coordinates must be finite");
    scale = std::max(scale, norm(v));
  }
  if (!(scale > 0.0)) throw std::invalid_argument("trap_check: every outline vertex is at the origin");
}

void validate(const Sweep_resolution& resolution) {
  if (resolution.directions < 4 || resolution.directions > max_resolution)
    throw std::invalid_argument("trap_check: directions must be in [4, 10^7], got " +
                                std::to_string(resolution.directions));
  if (resolution.placements < 2 || resolution.placements > max_resolution)
    throw std::invalid_argument("trap_check: placements must be in [2, 10^7], got " +
                                std::to_string(resolution.placements));
}

// The angle reduced to (-pi, pi], the range of atan2 (with +0 for a zero y).
double normalized(double angle) {
  if (angle > -pi && angle <= pi) return angle;
  double r = std::remainder(angle, 2 * pi);
  if (r <= -pi) r += 2 * pi;
  return r;
}

// Where the line of the ray from C in unit direction u meets the segment pq (parameter clamped to the
// segment), measured along u. For an edge whose angular span contains u this is the ray's crossing.
double edge_reach(const Vec& p, const Vec& q, const Vec& u) {
  const Vec d = sub(q, p);
  const double denominator = cross(u, d);
  if (denominator == 0.0) return std::max(0.0, std::max(dot(p, u), dot(q, u)));
  const double lambda = std::clamp(cross(p, u) / denominator, 0.0, 1.0);  // p + lambda d = s u
  return std::max(0.0, dot({p[0] + lambda * d[0], p[1] + lambda * d[1]}, u));
}

// The track frame's cut normal m = (sin phi, -cos phi), turned back into the part frame: the part frame's
// points are turned by alpha, so <R(alpha) p, m> = <p, R(-alpha) m>.
Vec cut_normal(double alpha_radians, double phi_radians) {
  const Vec m_track{std::sin(phi_radians), -std::cos(phi_radians)};
  const double ca = std::cos(alpha_radians), sa = std::sin(alpha_radians);
  return {ca * m_track[0] + sa * m_track[1], -sa * m_track[0] + ca * m_track[1]};
}

// y of the segment pq at abscissa x (parameter clamped to the segment); p, q have distinct x.
double edge_height(const Vec& p, const Vec& q, double x) {
  const double w = std::clamp((x - p[0]) / (q[0] - p[0]), 0.0, 1.0);
  return p[1] + w * (q[1] - p[1]);
}

// ---- Best item per elementary interval ----------------------------------------------------------

struct Cover {
  int first, last, item;  // the item spans elementary intervals first..last
};

// For each of `count` consecutive elementary intervals (angular sectors between consecutive vertex
// directions, or slabs between consecutive vertex abscissae), the item with the largest score among those
// that span it, -1 where none does. key(lo, hi) gives a point inside the union of intervals lo..hi and
// score(item, key) the item's value there. Valid because the items (edges of a simple polygon) that span a
// common range never change order inside it (they do not cross), so one comparison per node of a segment
// tree decides for the whole node: O(covers log count) scores, whatever the overlap of the spans.
template <class Key, class Score>
std::vector<int> best_cover(int count, const std::vector<Cover>& covers, const Key& key, const Score& score) {
  std::vector<int> result(std::size_t(std::max(count, 0)), -1);
  if (count <= 0) return result;
  int levels = 0;
  while ((1 << levels) < count) ++levels;
  const int size = 1 << levels;  // leaves size .. 2 size - 1; node v at depth d covers a run of 2^(levels - d)
  std::vector<int> best(2 * std::size_t(size), -1);
  std::vector<double> best_score(2 * std::size_t(size), 0.0);
  // Each node's key, made once: every item offered to a node asks for it. (Nodes wholly past `count` get
  // none; no item spans them.)
  std::vector<decltype(key(0, 0))> node_key(2 * std::size_t(size));
  for (int depth = 0; depth <= levels; ++depth) {
    const int first = 1 << depth, span = 1 << (levels - depth);
    for (int node = first; node < 2 * first; ++node) {
      const int lo = (node - first) * span;
      if (lo < count) node_key[std::size_t(node)] = key(lo, std::min(lo + span, count) - 1);
    }
  }
  const auto key_of = [&](int node) -> const auto& { return node_key[std::size_t(node)]; };
  const auto offer = [&](int node, int item) {
    const double s = score(item, key_of(node));
    if (best[std::size_t(node)] < 0 || s > best_score[std::size_t(node)]) {
      best[std::size_t(node)] = item;
      best_score[std::size_t(node)] = s;
    }
  };
  for (const Cover& c : covers) {  // the canonical nodes of [first, last], bottom-up
    for (int lo = c.first + size, hi = c.last + size + 1; lo < hi; lo >>= 1, hi >>= 1) {
      if (lo & 1) offer(lo++, c.item);
      if (hi & 1) offer(--hi, c.item);
    }
  }
  // Top-down: each node's winner against its parent's (which spans the node's whole range too).
  for (int node = 2; node < 2 * size; ++node) {
    const int inherited = best[std::size_t(node / 2)];
    if (inherited < 0) continue;
    if (best[std::size_t(node)] < 0) {
      best[std::size_t(node)] = inherited;  // its score is not needed: the children rescore it
      continue;
    }
    const double s = score(inherited, key_of(node));
    if (s > best_score[std::size_t(node)]) {
      best[std::size_t(node)] = inherited;
      best_score[std::size_t(node)] = s;
    }
  }
  for (int i = 0; i < count; ++i) result[std::size_t(i)] = best[std::size_t(size + i)];
  return result;
}

// ---- Widest gap of a set of pairs -----------------------------------------------------------------

double widest_gap_in_place(std::vector<Pair>& pairs) {
  if (pairs.empty()) return 0.0;
  double largest = 0.0;
  for (auto& p : pairs) {
    p[0] = std::max(0.0, p[0]);
    p[1] = std::max(0.0, p[1]);
    largest = std::max(largest, p[0]);
  }
  if (pairs.size() > 64 && largest > 0.0) {
    // Drop dominated pairs in O(size) before sorting: bucket by L (a higher bucket means a strictly larger
    // L); a pair whose R is matched in a higher bucket is dominated, and so is a pair with R = 0 -- neither
    // changes the down-closure's widest gap (pairs with R = 0 add only s = 0).
    const std::size_t buckets = pairs.size();
    const double scale = double(buckets) / largest;  // (a product per pair, not a quotient: monotone all the same)
    const auto bucket = [&](double l) { return std::min(buckets - 1, std::size_t(l * scale)); };
    std::vector<double> above(buckets, 0.0);  // max R per bucket, then max R over the buckets above
    for (const Pair& p : pairs) {
      double& r = above[bucket(p[0])];
      r = std::max(r, p[1]);
    }
    double running = 0.0;
    for (std::size_t b = buckets; b-- > 0;) {
      const double here = above[b];
      above[b] = running;
      running = std::max(running, here);
    }
    std::size_t kept = 0;
    for (const Pair& p : pairs)
      if (p[1] > above[bucket(p[0])]) pairs[kept++] = p;
    if (kept == 0) return 0.0;
    pairs.resize(kept);
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a[0] < b[0]; });
  double suffix_max = 0.0;  // max R over the pairs from the current group on
  double best = pairs.back()[0];  // x just beyond the largest L: nothing is safe there
  // Walk the groups of equal L from the largest down: on (previous level, level] the largest R with L >= x
  // is the suffix max from this group on; the infimum of x + M(x) there is approached at the previous level.
  std::size_t end = pairs.size();
  while (end > 0) {
    const double level = pairs[end - 1][0];
    std::size_t begin = end;
    while (begin > 0 && pairs[begin - 1][0] == level) suffix_max = std::max(suffix_max, pairs[--begin][1]);
    const double previous_level = begin > 0 ? pairs[begin - 1][0] : 0.0;
    best = std::min(best, previous_level + suffix_max);
    end = begin;
  }
  return best;
}

// The (L, R) pair of a line through C whose forward unit vector u has reach `ahead` (on u's side) and
// `behind` (on the other), measured along the unit normal m (k = <u, m>): whichever end lies ahead.
Pair line_pair(double ahead, double behind, double k) {
  const double x_forward = ahead * k, x_backward = -behind * k;
  return {std::max(0.0, -std::min(x_forward, x_backward)), std::max(0.0, std::max(x_forward, x_backward))};
}

// ---- Physical rule: one orientation's profile along the cut normal -----------------------------

// Elevations seen from C are kept as slopes (monotone in the angle): y / run, run = -x behind C and x ahead
// (run >= 0); +-infinity on the line x = 0. C itself is caught by the tolerance test first.
double slope(double y, double run) {
  if (run > 0.0) return y / run;
  return y > 0.0 ? infinity : (y < 0.0 ? -infinity : 0.0);
}

// What the physical test needs of one side: P n {x <= -t} (behind) or P n {x >= s} (ahead).
struct Side {
  bool present = false;          // P meets the half-plane
  bool near_c = false;           // a clipped point within the tolerance of C
  double high = -infinity, low = infinity;  // extreme elevation slopes of the clipped points
};

// Is C in the hull of A (behind) u B (ahead)? The hull meets the line x = 0 in the interval of the crossings
// of segments ab; segment ab passes above (below) C iff sigma_a + sigma_b >= 0 (<= 0), sigma the elevations
// seen from C (from -x behind, from +x ahead).
bool hull_contains_c(const Side& behind, const Side& ahead) {
  if (!behind.present || !ahead.present) return false;
  if (behind.near_c || ahead.near_c) return true;
  return std::atan(behind.high) + std::atan(ahead.high) >= -angle_tolerance &&
         std::atan(behind.low) + std::atan(ahead.low) <= angle_tolerance;
}

// Adds the line's highest and lowest points of P, at abscissa x (run = |x|), to a side.
void add_cut_points(Side& side, double x, double top, double bottom, double tolerance) {
  const double run = std::abs(x);
  side.high = std::max(side.high, slope(top, run));
  side.low = std::min(side.low, slope(bottom, run));
  side.near_c = side.near_c || within({x, top}, tolerance) || within({x, bottom}, tolerance);
}

// The polygon in the frame (m, across) (m a part-frame unit vector; C at the origin), ready for the physical
// test at any cut lines x = -t (behind C) and x = s (ahead): the extreme vertex slopes on either side (prefix /
// suffix over the vertices sorted by x) and the highest and lowest boundary points on any line x = const (the
// topmost and bottommost edge per slab between consecutive vertex abscissae). O(n log n), then O(log n) per
// side.
class Profile {
 public:
  Profile(const std::vector<Vec>& vertices, const Vec& m, double tolerance) : tolerance_(tolerance) {
    const Vec across{-m[1], m[0]};
    const std::size_t n = vertices.size();
    points_.resize(n);
    std::vector<std::pair<double, int>> order(n);
    for (std::size_t i = 0; i < n; ++i) {
      points_[i] = {dot(vertices[i], m), dot(vertices[i], across)};
      order[i] = {points_[i][0], int(i)};
      if (within(points_[i], tolerance_)) {
        near_min_x_ = std::min(near_min_x_, points_[i][0]);
        near_max_x_ = std::max(near_max_x_, points_[i][0]);
      }
    }
    std::sort(order.begin(), order.end());
    std::vector<int> index(n);
    for (std::vector<double>* v : {&xs_, &top_vertex_, &bottom_vertex_, &behind_high_, &behind_low_, &ahead_high_,
                                   &ahead_low_})
      v->reserve(n);
    for (const auto& [x, i] : order) {
      const Vec& p = points_[std::size_t(i)];
      if (xs_.empty() || x != xs_.back()) {
        xs_.push_back(x);
        top_vertex_.push_back(p[1]);
        bottom_vertex_.push_back(p[1]);
        behind_high_.push_back(-infinity);
        behind_low_.push_back(infinity);
        ahead_high_.push_back(-infinity);
        ahead_low_.push_back(infinity);
      }
      const std::size_t j = xs_.size() - 1;
      index[std::size_t(i)] = int(j);
      top_vertex_[j] = std::max(top_vertex_[j], p[1]);
      bottom_vertex_[j] = std::min(bottom_vertex_[j], p[1]);
      if (p[0] <= 0.0) {
        const double e = slope(p[1], -p[0]);
        behind_high_[j] = std::max(behind_high_[j], e);
        behind_low_[j] = std::min(behind_low_[j], e);
      }
      if (p[0] >= 0.0) {
        const double e = slope(p[1], p[0]);
        ahead_high_[j] = std::max(ahead_high_[j], e);
        ahead_low_[j] = std::min(ahead_low_[j], e);
      }
    }
    const std::size_t k = xs_.size();
    for (std::size_t j = 1; j < k; ++j) {  // prefix extremes behind, suffix extremes ahead
      behind_high_[j] = std::max(behind_high_[j], behind_high_[j - 1]);
      behind_low_[j] = std::min(behind_low_[j], behind_low_[j - 1]);
      ahead_high_[k - 1 - j] = std::max(ahead_high_[k - 1 - j], ahead_high_[k - j]);
      ahead_low_[k - 1 - j] = std::min(ahead_low_[k - 1 - j], ahead_low_[k - j]);
    }
    std::vector<Cover> covers;
    covers.reserve(n);
    for (std::size_t e = 0; e < n; ++e) {
      const int a = index[e], b = index[(e + 1) % n];
      if (a != b) covers.push_back({std::min(a, b), std::max(a, b) - 1, int(e)});  // vertical edges: at vertices
    }
    const auto key = [&](int lo, int hi) { return 0.5 * (xs_[std::size_t(lo)] + xs_[std::size_t(hi) + 1]); };
    top_ = best_cover(int(k) - 1, covers, key, [&](int e, double x) { return height(e, x); });
    bottom_ = best_cover(int(k) - 1, covers, key, [&](int e, double x) { return -height(e, x); });
  }

  double min_x() const { return xs_.front(); }
  double max_x() const { return xs_.back(); }
  const std::vector<double>& abscissae() const { return xs_; }

  // The placements t in (0, width) of a cut `width` wide (near cut line t
  // behind C, far one width - t ahead) at which the physical test is least
  // safe, so that an unsafe stretch of travel, however short, holds one of
  // them. Between consecutive placements at which a cut line meets a vertex,
  // each line crosses one slab: its highest point seen from C has slope
  // y0 / t - k behind (y = y0 + k x the slab's top edge at x = -t) and
  // z0 / s + k' ahead (s = width - t), and the hull of the two sides holds C
  // above it iff max(Vb, y0 / t - k) + max(Va, z0 / s + k') >= 0 (Vb, Va
  // the sides' vertices' highest slopes; atan(a) + atan(b) >= 0 iff a + b >=
  // 0). That sum is least at an end, where a max changes hands, or where
  // y0 / t + z0 / s is (y0, z0 > 0: at t / s = sqrt(y0 / z0)); the same for
  // the lowest points, with min and the greatest sum. Each end is taken a
  // hair inside, and the placements at the vertices themselves too.
  std::vector<double> least_safe_placements(double width) const {
    std::vector<double> ends{0.0, width};
    for (double x : xs_) {
      if (-x > 0.0 && -x < width) ends.push_back(-x);
      if (width - x > 0.0 && width - x < width) ends.push_back(width - x);
    }
    std::sort(ends.begin(), ends.end());
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
    std::vector<double> ts;
    const auto add = [&](double t, double a, double b) {
      if (t > a && t < b) ts.push_back(t);
    };
    for (std::size_t i = 0; i + 1 < ends.size(); ++i) {
      const double a = ends[i], b = ends[i + 1];
      if (i > 0) ts.push_back(a);
      const double hair = 1e-9 * (b - a);
      const double middle = 0.5 * (a + b);
      const Slab behind = slab_at(-middle), ahead = slab_at(width - middle);
      // (Where the sides' vertices alone hold C above and below, so does the
      // hull throughout: the larger slopes only add to it. On most parts
      // most intervals are such.)
      if (behind.inside && ahead.inside && behind.vertex_high + ahead.vertex_high >= 0.0 &&
          behind.vertex_low + ahead.vertex_low <= 0.0)
        continue;
      add(a + hair, a, b);
      add(b - hair, a, b);
      if (!behind.inside || !ahead.inside) continue;
      // (Slopes: behind, run t and height y0 - k t; ahead, run s and height z0 + k' s.)
      for (const bool top : {true, false}) {
        const double y0 = top ? behind.top_y0 : behind.bottom_y0, k = top ? behind.top_k : behind.bottom_k;
        const double z0 = top ? ahead.top_y0 : ahead.bottom_y0, k2 = top ? ahead.top_k : ahead.bottom_k;
        const double vb = top ? behind.vertex_high : behind.vertex_low;
        const double va = top ? ahead.vertex_high : ahead.vertex_low;
        // Where a cut point's slope meets the side's vertices' extreme.
        if (std::isfinite(vb) && vb + k != 0.0) add(y0 / (vb + k), a, b);
        if (std::isfinite(va) && va - k2 != 0.0) add(width - z0 / (va - k2), a, b);
        // Where y0 / t + z0 / s is least (top) or greatest (bottom) inside.
        if ((top && y0 > 0.0 && z0 > 0.0) || (!top && y0 < 0.0 && z0 < 0.0)) {
          const double ry = std::sqrt(std::fabs(y0)), rz = std::sqrt(std::fabs(z0));
          add(width * ry / (ry + rz), a, b);
        }
      }
    }
    std::sort(ts.begin(), ts.end());
    ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
    return ts;
  }

  // P n {x <= -t}, t >= 0.
  Side behind(double t) const {
    Side side;
    const double x = -t;
    if (!(x >= xs_.front())) return side;
    side.present = true;
    const std::size_t j = std::size_t(std::upper_bound(xs_.begin(), xs_.end(), x) - xs_.begin()) - 1;
    side.high = behind_high_[j];
    side.low = behind_low_[j];
    side.near_c = near_min_x_ <= x;
    double top, bottom;
    if (vertical_extent(x, top, bottom)) add_cut_points(side, x, top, bottom, tolerance_);
    return side;
  }

  // P n {x >= s}, s >= 0.
  Side ahead(double s) const {
    Side side;
    if (!(s <= xs_.back())) return side;
    side.present = true;
    const std::size_t j = std::size_t(std::lower_bound(xs_.begin(), xs_.end(), s) - xs_.begin());
    side.high = ahead_high_[j];
    side.low = ahead_low_[j];
    side.near_c = near_max_x_ >= s;
    double top, bottom;
    if (vertical_extent(s, top, bottom)) add_cut_points(side, s, top, bottom, tolerance_);
    return side;
  }

 private:
  double height(int e, double x) const {
    return edge_height(points_[std::size_t(e)], points_[(std::size_t(e) + 1) % points_.size()], x);
  }

  // Highest and lowest points of P on the line at abscissa x; false if the line misses P.
  bool vertical_extent(double x, double& top, double& bottom) const {
    if (x < xs_.front() || x > xs_.back()) return false;
    const std::size_t j = std::size_t(std::upper_bound(xs_.begin(), xs_.end(), x) - xs_.begin()) - 1;
    const std::size_t slabs = xs_.size() - 1;
    top = -infinity;
    bottom = infinity;
    const auto add_slab = [&](std::size_t slab) {
      if (top_[slab] >= 0) top = std::max(top, height(top_[slab], x));
      if (bottom_[slab] >= 0) bottom = std::min(bottom, height(bottom_[slab], x));
    };
    if (xs_[j] == x) {  // on a vertex abscissa: its vertices and the slabs on either side
      top = top_vertex_[j];
      bottom = bottom_vertex_[j];
      if (j > 0) add_slab(j - 1);
      if (j < slabs) add_slab(j);
    } else {
      add_slab(j);
    }
    return top >= bottom;
  }

  // The open slab that holds the line at abscissa x (not a vertex's): its
  // top and bottom edges' lines y = y0 + k x, and the highest and lowest
  // slopes seen from C of the vertices behind it (x < 0) or ahead of it
  // (x > 0), the side that line cuts off.
  struct Slab {
    bool inside = false;  // the line meets P
    double top_y0 = 0, top_k = 0, bottom_y0 = 0, bottom_k = 0;
    double vertex_high = -infinity, vertex_low = infinity;
  };
  Slab slab_at(double x) const {
    Slab slab;
    if (!(x > xs_.front() && x < xs_.back())) return slab;
    const std::size_t j = std::size_t(std::upper_bound(xs_.begin(), xs_.end(), x) - xs_.begin()) - 1;
    if (top_[j] < 0 || bottom_[j] < 0) return slab;
    const double x1 = xs_[j], x2 = xs_[j + 1];
    const auto line = [&](int e, double& y0, double& k) {
      const double h1 = height(e, x1), h2 = height(e, x2);
      k = (h2 - h1) / (x2 - x1);
      y0 = h1 - k * x1;
    };
    line(top_[j], slab.top_y0, slab.top_k);
    line(bottom_[j], slab.bottom_y0, slab.bottom_k);
    slab.inside = true;
    if (x < 0.0) {
      slab.vertex_high = behind_high_[j];
      slab.vertex_low = behind_low_[j];
    } else {
      slab.vertex_high = ahead_high_[j + 1];
      slab.vertex_low = ahead_low_[j + 1];
    }
    return slab;
  }

  double tolerance_;
  std::vector<Vec> points_;
  std::vector<double> xs_;  // distinct vertex abscissae, ascending
  std::vector<double> top_vertex_, bottom_vertex_;
  std::vector<double> behind_high_, behind_low_, ahead_high_, ahead_low_;  // slopes
  std::vector<int> top_, bottom_;  // per slab (xs_[j], xs_[j + 1])
  double near_min_x_ = infinity, near_max_x_ = -infinity;
};

// std::upper_bound in an ascending vector, in expected O(1): where each of
// `size` equal slices of [front, back] begins. Rounding (x - front) * scale
// is monotone in x, so a value in an earlier slice than x is below x and one
// in a later slice above it: the answer lies in x's own slice, found there
// by std::upper_bound, the same index as over the whole vector.
class Sorted_lookup {
 public:
  explicit Sorted_lookup(const std::vector<double>& sorted) : values_(sorted) {
    const std::size_t n = sorted.size();
    if (n == 0) return;
    const double range = sorted.back() - sorted.front();
    scale_ = range > 0.0 && std::isfinite(range) ? double(n) / range : 0.0;
    begins_.assign(n + 1, n);
    std::size_t i = 0;
    for (std::size_t s = 0; s <= n; ++s) {
      while (i < n && slice(sorted[i]) < s) ++i;
      begins_[s] = i;
    }
  }
  std::size_t upper_bound(double x) const {
    if (std::isnan(x)) return std::size_t(std::upper_bound(values_.begin(), values_.end(), x) - values_.begin());
    if (values_.empty()) return 0;
    const std::size_t s = slice(x);
    const auto first = values_.begin() + std::ptrdiff_t(begins_[s]);
    const auto last = s + 1 < begins_.size() ? values_.begin() + std::ptrdiff_t(begins_[s + 1]) : values_.end();
    return std::size_t(std::upper_bound(first, last, x) - values_.begin());
  }

 private:
  std::size_t slice(double x) const {
    const double position = (x - values_.front()) * scale_;
    if (!(position > 0.0)) return 0;
    return position >= double(values_.size()) ? values_.size() : std::size_t(position);
  }
  const std::vector<double>& values_;
  double scale_ = 0.0;
  std::vector<std::size_t> begins_;  // begins_[s]: the first index whose value lies in slice s or later
};

// For each of the ascending placements ts (C that far past the near cut line) of a cut `width` wide, the
// largest R over the pairs with L >= ts[i] - tolerance, -infinity where there is none: a pair serves the
// placements up to the last ts[i] <= L + tolerance. Pairs with L < 0 (no corner) serve none. passes_trap
// only asks whether best[i] >= width - ts[i] - tolerance, so pairs too short to pass that test at any
// placement they serve, L + R < width - 2 tolerance (with room for rounding), are left out: the answers
// are the same, and on a part that falls most pairs are such.
std::vector<double> best_reach_per_placement(const std::vector<Pair>& pairs, const std::vector<double>& ts,
                                             double width, double tolerance) {
  std::vector<double> best(ts.size(), -infinity);
  if (ts.empty()) return best;
  const double shortest_useful = (width - 2 * tolerance) * (1 - 1e-12);
  const auto fill = [&](const auto& served) {  // served(x): the number of ts <= x
    for (const Pair& p : pairs) {
      if (p[0] < 0.0 || p[0] + p[1] < shortest_useful) continue;
      const std::size_t count = served(p[0] + tolerance);
      if (count > 0) best[count - 1] = std::max(best[count - 1], p[1]);
    }
  };
  if (ts.size() <= screen_size_limit) {  // the screen's few placements: counted without branches
    fill([&](double x) {
      std::size_t count = 0;
      for (double t : ts) count += t <= x;
      return count;
    });
  } else {
    const Sorted_lookup placement_lookup(ts);
    fill([&](double x) { return placement_lookup.upper_bound(x); });
  }
  for (std::size_t i = ts.size() - 1; i-- > 0;) best[i] = std::max(best[i], best[i + 1]);
  return best;
}

// The same test at a fixed ascending list of distinct cut abscissae (those of one passes_trap call), without
// sorting the vertices: each vertex is filed under the nearest cut on its side, each edge into a segment tree
// over the cuts it spans. O(n log Q) for Q cuts, then O(1) per side.
class Cut_profile {
  // lower_bound / upper_bound in the cuts, started from a linear estimate (the cuts are nearly evenly spaced;
  // Sorted_lookup, for unevenly spaced values, makes the physical test about 60% slower here).
  std::size_t estimate(double x) const {
    const double e = (x - cuts_.front()) * inverse_step_;
    // (NaN where the cuts are so close that the step's inverse overflows and x is on the first: start there.)
    if (!(e > 0.0)) return 0;
    return e >= double(cuts_.size()) ? cuts_.size() : std::size_t(e);
  }
  std::size_t first_at_least(double x) const {
    std::size_t j = estimate(x);
    while (j > 0 && cuts_[j - 1] >= x) --j;
    while (j < cuts_.size() && cuts_[j] < x) ++j;
    return j;
  }
  std::size_t first_above(double x) const {
    std::size_t j = estimate(x);
    while (j > 0 && cuts_[j - 1] > x) --j;
    while (j < cuts_.size() && cuts_[j] <= x) ++j;
    return j;
  }

 public:
  Cut_profile(const std::vector<Vec>& vertices, const Vec& m, const std::vector<double>& cuts, double tolerance)
      : cuts_(cuts), tolerance_(tolerance) {
    const Vec across{-m[1], m[0]};
    const std::size_t n = vertices.size(), q = cuts.size();
    const double range = cuts.back() - cuts.front();
    inverse_step_ = q > 1 && range > 0.0 ? double(q - 1) / range : 0.0;
    std::vector<Vec> points(n);
    behind_high_.assign(q, -infinity);
    behind_low_.assign(q, infinity);
    ahead_high_.assign(q, -infinity);
    ahead_low_.assign(q, infinity);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec p{dot(vertices[i], m), dot(vertices[i], across)};
      points[i] = p;
      min_x_ = std::min(min_x_, p[0]);
      max_x_ = std::max(max_x_, p[0]);
      if (within(p, tolerance_)) {
        near_min_x_ = std::min(near_min_x_, p[0]);
        near_max_x_ = std::max(near_max_x_, p[0]);
      }
      if (p[0] <= 0.0) {  // behind every cut at or beyond it: filed under the first cut >= x
        const std::size_t j = first_at_least(p[0]);
        if (j < q) {
          const double e = slope(p[1], -p[0]);
          behind_high_[j] = std::max(behind_high_[j], e);
          behind_low_[j] = std::min(behind_low_[j], e);
        }
      }
      if (p[0] >= 0.0) {  // ahead of every cut at or before it: filed under the last cut <= x
        const std::size_t j = first_above(p[0]);
        if (j > 0) {
          const double e = slope(p[1], p[0]);
          ahead_high_[j - 1] = std::max(ahead_high_[j - 1], e);
          ahead_low_[j - 1] = std::min(ahead_low_[j - 1], e);
        }
      }
    }
    for (std::size_t j = 1; j < q; ++j) {
      behind_high_[j] = std::max(behind_high_[j], behind_high_[j - 1]);
      behind_low_[j] = std::min(behind_low_[j], behind_low_[j - 1]);
      ahead_high_[q - 1 - j] = std::max(ahead_high_[q - 1 - j], ahead_high_[q - j]);
      ahead_low_[q - 1 - j] = std::min(ahead_low_[q - 1 - j], ahead_low_[q - j]);
    }
    std::vector<Cover> covers;
    for (std::size_t e = 0; e < n; ++e) {
      const Vec& a = points[e];
      const Vec& b = points[(e + 1) % n];
      if (a[0] == b[0]) continue;  // vertical: its points on the cut are caught by its neighbours' end points
      const int first = int(first_at_least(std::min(a[0], b[0])));
      const int last = int(first_above(std::max(a[0], b[0]))) - 1;
      if (first <= last) covers.push_back({first, last, int(e)});
    }
    const auto height = [&](int e, double x) {
      return edge_height(points[std::size_t(e)], points[(std::size_t(e) + 1) % n], x);
    };
    // Inside a node's run of cuts both compared edges span every cut: compare strictly between the outer ones.
    const auto key = [&](int lo, int hi) { return lo == hi ? cuts[std::size_t(lo)] : 0.5 * (cuts[std::size_t(lo)] + cuts[std::size_t(hi)]); };
    const std::vector<int> top = best_cover(int(q), covers, key, height);
    const std::vector<int> bottom = best_cover(int(q), covers, key, [&](int e, double x) { return -height(e, x); });
    top_.assign(q, -infinity);
    bottom_.assign(q, infinity);
    for (std::size_t j = 0; j < q; ++j) {
      if (top[j] >= 0) top_[j] = height(top[j], cuts[j]);
      if (bottom[j] >= 0) bottom_[j] = height(bottom[j], cuts[j]);
    }
  }

  // P n {x <= cuts[j]}, cuts[j] <= 0.
  Side behind(std::size_t j) const {
    Side side;
    const double x = cuts_[j];
    if (!(x >= min_x_)) return side;
    side.present = true;
    side.high = behind_high_[j];
    side.low = behind_low_[j];
    side.near_c = near_min_x_ <= x;
    if (top_[j] >= bottom_[j]) add_cut_points(side, x, top_[j], bottom_[j], tolerance_);
    return side;
  }

  // P n {x >= cuts[j]}, cuts[j] >= 0.
  Side ahead(std::size_t j) const {
    Side side;
    const double x = cuts_[j];
    if (!(x <= max_x_)) return side;
    side.present = true;
    side.high = ahead_high_[j];
    side.low = ahead_low_[j];
    side.near_c = near_max_x_ >= x;
    if (top_[j] >= bottom_[j]) add_cut_points(side, x, top_[j], bottom_[j], tolerance_);
    return side;
  }

 private:
  const std::vector<double>& cuts_;
  double tolerance_;
  double inverse_step_ = 0.0;
  double min_x_ = infinity, max_x_ = -infinity;
  double near_min_x_ = infinity, near_max_x_ = -infinity;
  std::vector<double> behind_high_, behind_low_, ahead_high_, ahead_low_;  // slopes
  std::vector<double> top_, bottom_;  // highest / lowest point of P on each cut line
};

}  // namespace

// ---- Sweep_model: the radial function and the sampled lines, in the part frame -------------------

Sweep_model::Sweep_model(const Outline& outline, const Sweep_resolution& resolution, const Sweep_shortcuts& shortcuts)
    : vertices_(outline.vertices), resolution_(resolution), shortcuts_(shortcuts) {
  validate(outline);
  validate(resolution);
  const std::size_t n = vertices_.size();
  scale_ = 0.0;
  std::vector<double> radius(n);
  for (std::size_t i = 0; i < n; ++i) scale_ = std::max(scale_, radius[i] = norm(vertices_[i]));

  // Distinct vertex directions (every vertex other than C itself), ascending in (-pi, pi].
  std::vector<std::pair<double, int>> directions;
  directions.reserve(n);
  angles_.reserve(n);
  units_.reserve(n);
  vertex_reach_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec& v = vertices_[i];
    if (v[0] == 0.0 && v[1] == 0.0) continue;
    directions.emplace_back(std::atan2(v[1] + 0.0, v[0]), int(i));
  }
  std::sort(directions.begin(), directions.end());
  std::vector<int> direction_of(n, -1);
  for (const auto& [angle, i] : directions) {
    if (angles_.empty() || angle != angles_.back()) {
      angles_.push_back(angle);
      const Vec& v = vertices_[std::size_t(i)];
      const double r = radius[std::size_t(i)];
      units_.push_back({v[0] / r, v[1] / r});
      vertex_reach_.push_back(0.0);
    }
    direction_of[std::size_t(i)] = int(angles_.size()) - 1;
    vertex_reach_.back() = std::max(vertex_reach_.back(), radius[std::size_t(i)]);
  }
  const int m = int(angles_.size());

  // Every edge spans the sectors between its end points' directions (counter-clockwise from the end with the
  // smaller angle as seen from C, by the sign of the cross product); radial edges span none: their points on
  // the ray are caught at its vertices.
  std::vector<Cover> covers;
  covers.reserve(n);
  for (std::size_t e = 0; e < n; ++e) {
    const Vec& p = vertices_[e];
    const Vec& q = vertices_[(e + 1) % n];
    const int ip = direction_of[e], iq = direction_of[(e + 1) % n];
    if (ip < 0 || iq < 0 || ip == iq) continue;
    const double turn = cross(p, q);
    if (turn == 0.0) continue;
    const int a = turn > 0.0 ? ip : iq, b = turn > 0.0 ? iq : ip;  // counter-clockwise from a to b
    double extent = angles_[std::size_t(b)] - angles_[std::size_t(a)];
    if (extent < 0.0) extent += 2 * pi;
    if (extent > 1.5 * pi) continue;  // rounding contradicts the cross product: a (nearly) radial edge
    if (a < b) {
      covers.push_back({a, b - 1, int(e)});
    } else {
      covers.push_back({a, m - 1, int(e)});
      if (b > 0) covers.push_back({0, b - 1, int(e)});
    }
  }
  const auto sector_end = [&](int i) { return i < m ? angles_[std::size_t(i)] : angles_[0] + 2 * pi; };
  // A direction inside the sectors lo..hi: the bisector of their end directions.
  const auto inside = [&](int lo, int hi) {
    const double a = angles_[std::size_t(lo)], b = sector_end(hi + 1);
    if (b - a < 3.0) {  // well below pi: the sum of the end unit vectors, normalized
      const Vec& ua = units_[std::size_t(lo)];
      const Vec& ub = units_[std::size_t((hi + 1) % m)];
      const Vec sum{ua[0] + ub[0], ua[1] + ub[1]};
      const double r = norm(sum);
      return Vec{sum[0] / r, sum[1] / r};
    }
    return unit_at(0.5 * (a + b));
  };
  sector_edge_ = best_cover(
      m, covers, inside,
      [&](int e, const Vec& u) { return edge_reach(vertices_[std::size_t(e)], vertices_[(std::size_t(e) + 1) % n], u); });
  // On a vertex direction: the farther of the one-sided limits (and the vertices on that ray).
  for (int i = 0; i < m; ++i) {
    const Vec& u = units_[std::size_t(i)];
    vertex_reach_[std::size_t(i)] = std::max(
        {vertex_reach_[std::size_t(i)], sector_reach((i + m - 1) % m, u), sector_reach(i, u)});
  }

  // Sampled lines: one through every vertex direction (exact on the vertex's side), and `directions` evenly
  // spaced ones per half turn, those within vertex_direction_gap of a vertex line dropped. The vertex lines
  // come in two ascending runs (directions in (-pi, 0) and = pi, turned by pi; directions in [0, pi)),
  // merged; the reaches on the other side are found by monotone cursors over the sorted directions.
  const int zero = int(std::lower_bound(angles_.begin(), angles_.end(), 0.0) - angles_.begin());
  const bool at_pi = angles_.back() == pi;
  const int upper_end = at_pi ? m - 1 : m;
  const auto psi_of = [&](int i) {
    const double theta = angles_[std::size_t(i)];
    return theta >= 0.0 && theta < pi ? theta : (theta < 0.0 ? theta + pi : 0.0);
  };
  std::vector<int> vertex_order;  // direction indices by the angle of their line
  vertex_order.reserve(std::size_t(m));
  {
    int lower = 0, upper = zero;
    if (at_pi) vertex_order.push_back(m - 1);  // the line at angle 0
    while (lower < zero || upper < upper_end) {
      const bool take_lower = upper >= upper_end || (lower < zero && psi_of(lower) < psi_of(upper));
      vertex_order.push_back(take_lower ? lower++ : upper++);
    }
  }
  const auto vertex_line = [&](int i) {
    const double theta = angles_[std::size_t(i)];
    const Vec& u = units_[std::size_t(i)];
    if (theta >= 0.0 && theta < pi) return Line{theta, u, vertex_reach_[std::size_t(i)], -1.0};
    return Line{psi_of(i), neg(u), -1.0, vertex_reach_[std::size_t(i)]};
  };
  const auto line_gap = [](double a, double b) {  // angle between two lines (mod pi)
    const double d = std::fmod(std::abs(a - b), pi);
    return std::min(d, pi - d);
  };
  lines_.reserve(vertex_order.size() + std::size_t(resolution_.directions));
  std::size_t next_vertex = 0;
  for (int k = 0; k < resolution_.directions; ++k) {
    const double psi = pi * k / resolution_.directions;
    while (next_vertex < vertex_order.size() && psi_of(vertex_order[next_vertex]) < psi)
      lines_.push_back(vertex_line(vertex_order[next_vertex++]));
    bool near_vertex = false;
    for (const std::size_t j : {next_vertex, next_vertex - 1, std::size_t(0), vertex_order.size() - 1})
      if (j < vertex_order.size()) near_vertex = near_vertex || line_gap(psi, psi_of(vertex_order[j])) < vertex_direction_gap;
    if (!near_vertex) lines_.push_back({psi, unit_at(psi), -1.0, -1.0});
  }
  while (next_vertex < vertex_order.size()) lines_.push_back(vertex_line(vertex_order[next_vertex++]));
  // Forward directions psi ascend in [0, pi], backward ones psi - pi in [-pi, 0].
  std::size_t forward_cursor = 0, backward_cursor = 0;
  for (Line& line : lines_) {
    if (line.ahead < 0.0) line.ahead = reach_from(line.psi, line.u, forward_cursor);
    if (line.behind < 0.0) line.behind = reach_from(line.psi - pi, neg(line.u), backward_cursor);
    line.ahead_limits = one_sided_reaches(line.psi, line.u, line.ahead);
    line.behind_limits = one_sided_reaches(line.psi - pi, neg(line.u), line.behind);
  }
}

std::array<double, 2> Sweep_model::one_sided_reaches(double theta, const std::array<double, 2>& u, double reach) const {
  theta = normalized(theta);
  const auto it = std::lower_bound(angles_.begin(), angles_.end(), theta);
  if (it == angles_.end() || *it != theta) return {reach, reach};  // inside a sector: continuous
  const int i = int(it - angles_.begin());
  const int before = i > 0 ? i - 1 : int(angles_.size()) - 1;  // the sector ending at the vertex direction
  return {sector_reach(before, u), sector_reach(i, u)};
}

double Sweep_model::sector_reach(int sector, const std::array<double, 2>& u) const {
  const int e = sector_edge_[std::size_t(sector)];
  if (e < 0) return 0.0;
  return edge_reach(vertices_[std::size_t(e)], vertices_[(std::size_t(e) + 1) % vertices_.size()], u);
}

double Sweep_model::reach_from(double theta, const std::array<double, 2>& u, std::size_t& cursor) const {
  theta = normalized(theta);
  if (theta < angles_.front()) return sector_reach(int(angles_.size()) - 1, u);  // the sector across -pi
  if (angles_[cursor] > theta) cursor = 0;  // not ascending: start over
  while (cursor + 1 < angles_.size() && angles_[cursor + 1] <= theta) ++cursor;
  if (angles_[cursor] == theta) return vertex_reach_[cursor];
  return sector_reach(int(cursor), u);
}

double Sweep_model::reach_at(double theta, const std::array<double, 2>& u) const {
  theta = normalized(theta);
  const auto it = std::upper_bound(angles_.begin(), angles_.end(), theta);
  if (it == angles_.begin()) return sector_reach(int(angles_.size()) - 1, u);  // the sector across -pi
  const std::size_t i = std::size_t(it - angles_.begin()) - 1;
  if (angles_[i] == theta) return vertex_reach_[i];
  return sector_reach(int(i), u);
}

double Sweep_model::reach(double theta_radians) const {
  if (!std::isfinite(theta_radians)) throw std::invalid_argument("trap_check: theta must be finite");
  const double theta = normalized(theta_radians);
  return reach_at(theta, unit_at(theta));
}

std::size_t Sweep_model::sampled_lines() const { return lines_.size(); }

// (L, R) of every sampled line, measured along the part-frame unit vector m (the cut normal turned back into
// the part frame); corners[j] = the componentwise max over lines j and j + 1 (cyclically; the last with the
// first turned by pi), or (-1, -1) where the vertical (<u, m> = 0) lies strictly between them: there both
// ends run monotonically to C, so the corner is dominated by the two samples.
void Sweep_model::frame_pairs(const std::array<double, 2>& m, std::vector<std::array<double, 2>>& samples,
                              std::vector<std::array<double, 2>>& corners) const {
  const std::size_t count = lines_.size();
  samples.resize(count);
  corners.resize(count);
  std::vector<double> k(count);
  for (std::size_t j = 0; j < count; ++j) {
    k[j] = dot(lines_[j].u, m);
    samples[j] = line_pair(lines_[j].ahead, lines_[j].behind, k[j]);
  }
  for (std::size_t j = 0; j < count; ++j) {
    const std::size_t next = j + 1 < count ? j + 1 : 0;
    const double k_next = j + 1 < count ? k[next] : -k[next];
    if (k[j] * k_next < 0.0) {
      corners[j] = {-1.0, -1.0};
    } else {
      corners[j] = {std::max(samples[j][0], samples[next][0]), std::max(samples[j][1], samples[next][1])};
    }
  }
}

Pair Sweep_model::segment_pair(double psi, const Vec& m) const {
  const Vec u = unit_at(psi);
  return line_pair(reach_at(psi, u), reach_at(psi + pi, neg(u)), dot(u, m));
}

// Between consecutive samples each end of the support segment moves along one edge, so L and R are monotone
// and L + R, a linear function of tan(psi - c) plus a Moebius one without a pole there, is convex or concave:
// it has at most one critical point, and at most one root of L + R = width on either side of it. An unsafe
// interval that starts where M(t) is continuous starts at such a root, on the piece that holds the staircase
// there, where L + R falls as L grows (see the header). This finds those roots on the pieces that could hold
// the staircase below the width (L and R moving oppositely; min L + min R below the width and max L + max R
// not; min L plus the samples' largest R at L >= max L below it), and returns placements past them, and at
// each such piece's least L + R where that is below the width, ascending.
std::vector<double> Sweep_model::crossing_placements(const Vec& m, const std::vector<Pair>& samples,
                                                     const std::vector<Pair>& corners, double width,
                                                     double tolerance) const {
  const double limit = width - tolerance;
  struct Piece {
    double begin, end;     // psi, a hair inside the lines
    Pair first, last;      // the chords' limits at the two lines
    double least_behind, most_behind;
  };
  std::vector<Piece> pieces;
  const std::size_t count = lines_.size();
  for (std::size_t j = 0; j < count; ++j) {
    if (corners[j][0] < 0.0 || corners[j][0] + corners[j][1] < width) continue;  // the vertical between, or short
    // The chords' limits at the two lines (a line through a vertex has the larger one-sided limit as its
    // sample); the search runs a hair inside, where the rays meet the piece's edges.
    const std::size_t next = j + 1 < count ? j + 1 : 0;
    const Line& a = lines_[j];
    const Line& b = lines_[next];
    const Pair first = line_pair(a.ahead_limits[1], a.behind_limits[1], dot(a.u, m));
    const Pair last = line_pair(b.ahead_limits[0], b.behind_limits[0], dot(b.u, m));
    if (!((last[0] - first[0]) * (last[1] - first[1]) < 0.0)) continue;  // L and R not opposite
    const double least_behind = std::min(first[0], last[0]), most_behind = std::max(first[0], last[0]);
    if (least_behind + std::min(first[1], last[1]) >= limit || most_behind + std::max(first[1], last[1]) < width)
      continue;
    const double begin = a.psi, end = j + 1 < count ? b.psi : b.psi + pi;
    const double shave = std::min(1e-3 * refinement_min_width, 0.25 * (end - begin));
    pieces.push_back({begin + shave, end - shave, first, last, least_behind, most_behind});
  }
  if (pieces.empty()) return {};
  // The samples' largest R at L >= each piece's max L, in one pass over the samples.
  std::vector<double> levels;
  for (const Piece& piece : pieces) levels.push_back(piece.most_behind);
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  const std::vector<double> staircase = best_reach_per_placement(samples, levels, width, tolerance);

  const auto sum = [&](double psi) {
    const Pair p = segment_pair(psi, m);
    return p[0] + p[1];
  };
  // The psi in [lo, hi] of least sign * (L + R) (golden section, to refinement_min_width).
  const auto least = [&](double lo, double hi, double sign) {
    constexpr double golden = 0.61803398874989484820;
    double x1 = hi - golden * (hi - lo), x2 = lo + golden * (hi - lo);
    double f1 = sign * sum(x1), f2 = sign * sum(x2);
    while (hi - lo > refinement_min_width) {
      if (f1 <= f2) {
        hi = x2, x2 = x1, f2 = f1;
        x1 = hi - golden * (hi - lo), f1 = sign * sum(x1);
      } else {
        lo = x1, x1 = x2, f1 = f2;
        x2 = lo + golden * (hi - lo), f2 = sign * sum(x2);
      }
    }
    return 0.5 * (lo + hi);
  };
  const double beyond = critical_placement_offset * scale_;
  std::vector<double> ts;
  for (const Piece& piece : pieces) {
    const std::size_t level = std::size_t(std::lower_bound(levels.begin(), levels.end(), piece.most_behind) - levels.begin());
    if (piece.least_behind + std::max(0.0, staircase[level]) >= limit) continue;  // the samples hold C there
    const double lo = piece.begin, hi = piece.end;
    double critical = least(lo, hi, 1.0);
    if (critical - lo < 2 * refinement_min_width || hi - critical < 2 * refinement_min_width)
      critical = least(lo, hi, -1.0);  // concave or monotone
    const bool behind_grows = piece.last[0] > piece.first[0];  // with psi
    for (const auto& [u, v] : {std::pair{lo, critical}, std::pair{critical, hi}}) {
      // L + R is monotone on [u, v]: a root where it falls as L grows has `above` (>= width) at the end of
      // smaller L and `below` at the other.
      double above = behind_grows ? u : v, below = behind_grows ? v : u;
      if (!(sum(above) >= width && sum(below) < width)) continue;
      for (int step = 0; step < 100 && std::fabs(below - above) > 1e-3 * refinement_min_width; ++step) {
        const double middle = 0.5 * (above + below);
        if (middle == above || middle == below) break;
        (sum(middle) >= width ? above : below) = middle;
      }
      // The unsafe interval that starts at the root can be deep only some way past it (where L + R is
      // nearly flat, or where the next piece takes over, the root lying near this one's end): placements at
      // offsets growing fourfold from `beyond` (1e-9 of the size) up to the width: 16 at most, since a cut
      // wider than the part along m fails on its extents first.
      const double root = segment_pair(below, m)[0];
      for (double offset = beyond; root + offset < width; offset *= 4)
        if (root + offset > 0.0) ts.push_back(root + offset);
    }
    // And at the piece's least L + R, where that is the deepest.
    const Pair at_critical = segment_pair(critical, m);
    if (at_critical[0] + at_critical[1] < limit && at_critical[0] > 0.0 && at_critical[0] < width)
      ts.push_back(at_critical[0]);
  }
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  return ts;
}

Width_bounds Sweep_model::safe_width(double alpha_radians, Safety_rule rule) const {
  if (!std::isfinite(alpha_radians)) throw std::invalid_argument("trap_check: alpha must be finite");
  // The track's +x axis in the part frame: R(-alpha) (1, 0).
  const Vec m{std::cos(alpha_radians), -std::sin(alpha_radians)};
  const double tolerance = relative_length_tolerance * scale_;
  Width_bounds raw{0.0, 0.0};
  if (rule == Safety_rule::support_segment) {
    std::vector<Pair> samples, corners;
    frame_pairs(m, samples, corners);
    raw = {widest_gap_in_place(samples), widest_gap_in_place(corners)};
  } else {
    const Profile profile(vertices_, m, tolerance);
    const double behind_extent = -profile.min_x(), ahead_extent = profile.max_x();
    if (behind_extent > 0.0 && ahead_extent > 0.0) {
      const int placements = resolution_.placements;
      std::vector<double> ts;
      for (int k = 0; k <= placements; ++k)
        ts.push_back(k == placements ? behind_extent : behind_extent * k / placements);
      for (const double x : profile.abscissae())
        if (x < 0.0) ts.push_back(-x);
      std::sort(ts.begin(), ts.end());
      ts.erase(std::unique(ts.begin(), ts.end()), ts.end());

      std::vector<Pair> lower_pairs, upper_pairs;
      double previous_low = 0.0, previous_high = ahead_extent;  // S(t) <= extent ahead
      for (std::size_t k = 0; k < ts.size(); ++k) {
        const double t = ts[k];
        const Side behind = profile.behind(t);
        const auto safe = [&](double s) { return hull_contains_c(behind, profile.ahead(s)); };
        double low, high;
        if (!safe(0.0)) {
          low = high = 0.0;  // unsafe for every gap at this t and beyond: neutral pair
        } else if (safe(ahead_extent)) {
          low = high = ahead_extent;
        } else {
          low = 0.0;
          high = ahead_extent;
          // S is non-increasing in t: the previous bracket's upper end is unsafe here too, and if its lower
          // end is still safe the previous bracket holds as it is.
          if (previous_low > 0.0 && previous_low < ahead_extent) {
            if (safe(previous_low)) {
              low = previous_low;
              high = std::min(high, previous_high);
            } else {
              high = previous_low;
            }
          }
          for (int i = 0; i < 200 && high - low > bisection_relative_tolerance * scale_; ++i) {
            const double mid = 0.5 * (low + high);
            (safe(mid) ? low : high) = mid;
          }
        }
        lower_pairs.push_back({t, low});
        if (k > 0) upper_pairs.push_back({t, previous_high});
        previous_low = low;
        previous_high = high;
      }
      raw = {widest_gap_in_place(lower_pairs), widest_gap_in_place(upper_pairs)};
    }
  }
  return {std::max(0.0, raw.lower - tolerance), raw.upper + tolerance};
}

// At the first placement C is on the near cut line and the far one is `width` ahead of it, at the last the
// reverse: a part shorter than that along m, ahead of C or behind it, falls there.
bool Sweep_model::shorter_than_cut(const Vec& m, double width, Safety_rule rule) const {
  double min_x = infinity, max_x = -infinity;  // of <v, m>
  for (const Vec& v : vertices_) {
    const double x = dot(v, m);
    min_x = std::min(min_x, x);
    max_x = std::max(max_x, x);
  }
  // Physical rule: the whole test's own comparison (its profile's abscissae are these products, its cuts
  // at -width and +width there). Support rule: no segment reaches beyond the extent by more than rounding
  // (nor less than 0: reaches are clamped there, as where C lies outside the part's extent), and an active
  // one must reach the width to within the tolerance.
  if (rule == Safety_rule::physical) return width > max_x || -width < min_x;
  const double reach = width - relative_length_tolerance * scale_ - extent_room * scale_;
  return reach > std::max(max_x, 0.0) || reach > std::max(-min_x, 0.0);
}

bool Sweep_model::shorter_than_cut(double alpha_radians, double phi_radians, double width, Safety_rule rule) const {
  return shorter_than_cut(cut_normal(alpha_radians, phi_radians), width, rule);
}

bool Sweep_model::passes_trap(double alpha_radians, double phi_radians, double width, Safety_rule rule) const {
  if (!std::isfinite(alpha_radians)) throw std::invalid_argument("trap_check: alpha must be finite");
  if (!(phi_radians > 0.0 && phi_radians < pi)) throw std::invalid_argument("trap_check: phi must be in (0, pi)");
  if (!(width >= 0.0) || !std::isfinite(width)) throw std::invalid_argument("trap_check: width must be >= 0");
  if (width == 0.0) return true;

  // The track frame: the cut lies between <p, m> = 0 and <p, m> = width (m in the part frame).
  const Vec m = cut_normal(alpha_radians, phi_radians);
  const double tolerance = relative_length_tolerance * scale_;
  const int placements = resolution_.placements;
  // C steps along +x with <C, m> = offset(k); y does not matter. An end point is on the track behind iff it
  // lies at least offset behind C along m, ahead iff at least width - offset ahead.
  const auto offset = [&](int k) { return k == placements ? width : width * k / placements; };

  if (shortcuts_.extents_first && shorter_than_cut(m, width, rule)) return false;

  // The screen: every screen_stride-th evenly spaced placement (the same values), tested first. A part that
  // falls mostly falls at one of them, and a rejection needs only one unsafe placement; the whole test runs
  // only where the screen finds none. The verdict is the whole test's: it tests these placements too.
  std::vector<double> screen;
  for (int k = 0; k < placements; k += screen_stride) screen.push_back(offset(k));
  screen.push_back(offset(placements));

  if (rule == Safety_rule::physical) {
    // Every placement of the ascending offsets, C-relative: the cut lines at x = -offset behind and
    // x = width - offset ahead, along m.
    const auto all_safe = [&](const std::vector<double>& offsets) {
      std::vector<double> cuts;
      cuts.reserve(2 * offsets.size());
      for (auto t = offsets.rbegin(); t != offsets.rend(); ++t) cuts.push_back(-*t);
      for (auto t = offsets.rbegin(); t != offsets.rend(); ++t) cuts.push_back(width - *t);
      cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());  // ascending: -width .. 0 .. width
      const Cut_profile profile(vertices_, m, cuts, tolerance);
      const auto cut = [&](double x) { return std::size_t(std::lower_bound(cuts.begin(), cuts.end(), x) - cuts.begin()); };
      for (double t : offsets)
        if (!hull_contains_c(profile.behind(cut(-t)), profile.ahead(cut(width - t)))) return false;
      return true;
    };
    if (!all_safe(screen)) return false;
    std::vector<double> offsets;
    for (int k = 0; k <= placements; ++k) offsets.push_back(offset(k));
    if (!all_safe(offsets)) return false;
    // Safe at every step: the placements between them where the test is
    // least safe, which an unsafe stretch shorter than a step holds.
    const Profile profile(vertices_, m, tolerance);
    for (double t : profile.least_safe_placements(width))
      if (!hull_contains_c(profile.behind(t), profile.ahead(width - t))) return false;
    return true;
  }

  std::vector<Pair> samples, corners;
  frame_pairs(m, samples, corners);
  {
    // Unsafe at a screened placement: no sampled segment is active, nor could one between samples be.
    const std::vector<double> screen_sample = best_reach_per_placement(samples, screen, width, tolerance);
    const std::vector<double> screen_corner = best_reach_per_placement(corners, screen, width, tolerance);
    for (std::size_t i = 0; i < screen.size(); ++i) {
      const double need_ahead = width - screen[i];
      if (screen_sample[i] < need_ahead - tolerance && screen_corner[i] < need_ahead - tolerance) return false;
    }
  }
  // The placements: the evenly spaced ones, plus one just beyond 0 and just beyond the behind-end L of every
  // sampled segment (C a little more than L past the near cut line): where M(t) = sup{R : L >= t} drops (at
  // the L of the last segment in reach, which is a sample's: between consecutive samples L and R are
  // monotone, so the extremes are at the samples), an unsafe interval can start, as short as g - F where g
  // is only a little above F, so that evenly spaced placements alone step over it. Where all of those are
  // safe, the placements past the crossings of L + R with the width between samples (where an unsafe
  // interval starts with M continuous) are tested too.
  const double beyond = critical_placement_offset * scale_;
  std::vector<double> ts;
  ts.reserve(std::size_t(placements) + 1 + samples.size());
  for (int k = 0; k <= placements; ++k) ts.push_back(offset(k));
  if (beyond < width) ts.push_back(beyond);  // just beyond t = 0 (the formula's level 0)
  for (const Pair& p : samples) {
    const double t = p[0] + beyond;
    if (t > 0.0 && t < width) ts.push_back(t);
  }
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  const std::size_t count = lines_.size();

  struct Point {
    double psi, behind, ahead;
  };
  const auto evaluate = [&](double psi) {
    const Pair p = segment_pair(psi, m);
    return Point{psi, p[0], p[1]};
  };
  // Whether an active segment holds C at every one of the ascending placements `at`.
  const auto supported = [&](const std::vector<double>& at) {
    const std::vector<double> best_sample = best_reach_per_placement(samples, at, width, tolerance);
    const std::vector<double> best_corner = best_reach_per_placement(corners, at, width, tolerance);
    for (std::size_t i = 0; i < at.size(); ++i) {
      const double need_behind = at[i], need_ahead = width - need_behind;
      if (best_sample[i] >= need_ahead - tolerance) continue;   // a sampled segment is active
      if (best_corner[i] < need_ahead - tolerance) return false;  // none between samples either
      const auto active = [&](double behind, double ahead) {
        return behind >= need_behind - tolerance && ahead >= need_ahead - tolerance;
      };
      // Bisection inside every pair of consecutive samples whose corner is active (between samples each end
      // moves monotonically along one edge).
      bool safe = false;
      for (std::size_t j = 0; j < count && !safe; ++j) {
        if (!active(corners[j][0], corners[j][1])) continue;
        const std::size_t next = j + 1 < count ? j + 1 : 0;
        const Point a{lines_[j].psi, samples[j][0], samples[j][1]};
        const Point b{j + 1 < count ? lines_[next].psi : lines_[next].psi + pi, samples[next][0], samples[next][1]};
        std::vector<std::pair<Point, Point>> stack{{a, b}};
        int evaluations = 0;
        while (!stack.empty() && evaluations < 4000) {
          const auto [lo, hi] = stack.back();
          stack.pop_back();
          if (hi.psi - lo.psi < refinement_min_width) continue;
          const Point mid = evaluate(0.5 * (lo.psi + hi.psi));
          ++evaluations;
          if (active(mid.behind, mid.ahead)) {
            safe = true;
            break;
          }
          if (active(std::max(lo.behind, mid.behind), std::max(lo.ahead, mid.ahead))) stack.push_back({lo, mid});
          if (active(std::max(mid.behind, hi.behind), std::max(mid.ahead, hi.ahead))) stack.push_back({mid, hi});
        }
      }
      if (!safe) return false;
    }
    return true;
  };
  if (!supported(ts)) return false;
  const std::vector<double> crossings = crossing_placements(m, samples, corners, width, tolerance);
  return crossings.empty() || supported(crossings);
}

// ---- Free functions ---------------------------------------------------------------------------------

double widest_gap_of_pairs(std::vector<std::array<double, 2>> pairs) { return widest_gap_in_place(pairs); }

namespace {

// The free functions' model: the last one built on this thread, reused while the outline (compared vertex by
// vertex, O(n)) and the resolution stay the same. A pure memo: the answers are those of a fresh model.
const Sweep_model& model_for(const Outline& outline, const Sweep_resolution& resolution) {
  thread_local std::unique_ptr<Sweep_model> model;
  thread_local Outline outline_key;
  thread_local Sweep_resolution resolution_key;
  if (!model || resolution.directions != resolution_key.directions ||
      resolution.placements != resolution_key.placements || outline.vertices != outline_key.vertices) {
    model.reset();
    model = std::make_unique<Sweep_model>(outline, resolution);  // throws on bad input: nothing cached
    outline_key = outline;
    resolution_key = resolution;
  }
  return *model;
}

}  // namespace

Width_bounds sweep_safe_width(const Outline& outline, double alpha_radians, Safety_rule rule,
                              const Sweep_resolution& resolution) {
  return model_for(outline, resolution).safe_width(alpha_radians, rule);
}

bool sweep_passes_trap(const Outline& outline, double alpha_radians, double phi_radians, double width,
                       Safety_rule rule, const Sweep_resolution& resolution) {
  return model_for(outline, resolution).passes_trap(alpha_radians, phi_radians, width, rule);
}

Outline make_outline(const std::vector<std::array<double, 2>>& points, std::array<double, 2> center_of_mass) {
  Outline outline;
  for (const Vec& p : points) {
    const Vec q = sub(p, center_of_mass);
    if (outline.vertices.empty() || outline.vertices.back() != q) outline.vertices.push_back(q);
  }
  while (outline.vertices.size() > 1 && outline.vertices.front() == outline.vertices.back()) outline.vertices.pop_back();
  double twice_area = 0.0;
  const std::size_t n = outline.vertices.size();
  for (std::size_t i = 0; i < n; ++i) twice_area += cross(outline.vertices[i], outline.vertices[(i + 1) % n]);
  if (twice_area < 0.0) std::reverse(outline.vertices.begin(), outline.vertices.end());
  return outline;
}

std::array<double, 2> area_centroid(const std::vector<std::array<double, 2>>& points) {
  if (points.size() < 3) throw std::invalid_argument("trap_check: a polygon needs at least 3 vertices");
  // Relative to the first point, for accuracy.
  const Vec origin = points.front();
  double twice_area = 0.0, cx = 0.0, cy = 0.0;
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec p = sub(points[i], origin), q = sub(points[(i + 1) % n], origin);
    const double c = cross(p, q);
    twice_area += c;
    cx += (p[0] + q[0]) * c;
    cy += (p[1] + q[1]) * c;
  }
  if (twice_area == 0.0) throw std::invalid_argument("trap_check: zero-area polygon");
  return {origin[0] + cx / (3.0 * twice_area), origin[1] + cy / (3.0 * twice_area)};
}

}  // namespace partfeed::trap_check
