// The bounds that let an evaluation of F_safe leave cones out (Orientation_range, safe_width.h): over a range
// of track orientations, an upper bound on the cosine of every chord direction of a cone with the track's, a
// lower bound on that of one direction, and lower bounds on the reaches of a chord that an evaluation sees
// among a cone's chords. Each is compared with the cosines and reaches sampled over the range and the cone,
// and with the exact extremes worked out from angles; on the cones of seeded random parts, at single
// orientations, over the arcs whose cones Cone_index lists, and over random ranges.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "trap/safe_width.h"
#include "trap/star_hull.h"
#include "trap/support_cones.h"
#include "trap/trap_test_parts.h"

using namespace partfeed;
using namespace partfeed::test;
using trap_detail::Cone_index;
using trap_detail::Orientation_range;
using trap_detail::Support_cone;

namespace {

constexpr std::uint64_t seed = 20261214;
constexpr double pi = 3.14159265358979323846;

// The largest cosine over the directions [low, high] (radians, high - low < 2 pi).
double largest_cosine_between(double low, double high) {
  if (std::floor(high / (2 * pi)) * 2 * pi >= low) return 1;  // a multiple of 2 pi lies within
  return std::max(std::cos(low), std::cos(high));
}

// The least cosine over the directions [low, high].
double least_cosine_between(double low, double high) { return -largest_cosine_between(low + pi, high + pi); }

struct Range {
  double middle, half_width;
};

// Ranges to try: single orientations, the arcs Cone_index lists its cones for, and random widths up to a
// sixth of a turn.
std::vector<Range> ranges(Rng& rng) {
  std::vector<Range> out;
  for (int k = 0; k < 20; ++k) out.push_back({2 * pi * uniform_unit(rng) - pi, 0.0});
  for (std::size_t a = 0; a < Cone_index::arc_count; a += 7) {
    const double middle = -pi + (static_cast<double>(a) + 0.5) * Cone_index::arc_width;
    out.push_back({middle, 0.5 * Cone_index::arc_width});
  }
  for (int k = 0; k < 20; ++k) out.push_back({2 * pi * uniform_unit(rng) - pi, 0.5 * uniform_unit(rng)});
  return out;
}

// Calls check(part, its cones, range, its Orientation_range) for 40 seeded random parts and each of their
// ranges (drawn from the random stream `stream`).
template <class Check>
void on_random_parts(std::uint64_t stream, Check check) {
  for (std::size_t i = 0; i < 40; ++i) {
    Rng rng(seed + stream + i);
    const Trap_test_part t = trap_test_part(seed, i);
    const std::vector<Support_cone> cones = trap_detail::support_cones(trap_detail::build_star_hull(t.part));
    for (const Range& r : ranges(rng)) check(t, cones, r, Orientation_range(r.middle, r.half_width));
  }
}

}  // namespace

TEST_CASE("an orientation range bounds the cosine of a cone's chords with the track", "[trap][property]") {
  on_random_parts(0, [](const Trap_test_part& t, const std::vector<Support_cone>& cones, const Range& r,
                        const Orientation_range& range) {
    for (const Support_cone& cone : cones) {
      // Track-frame directions: the part frame's turned by alpha.
      const double low = cone.begin + r.middle - r.half_width, high = cone.end + r.middle + r.half_width;
      const double bound = range.largest_cosine(cone);
      INFO(t.description << ", range " << r.middle << " +- " << r.half_width << ", cone [" << cone.begin << ", "
                         << cone.end << "]: bound " << bound);
      CHECK(bound >= largest_cosine_between(low, high) - 1e-12);
      CHECK(bound <= largest_cosine_between(low, high) + 1e-9);  // tight: exact but for rounding
      double sampled = -1;
      for (int a = 0; a <= 8; ++a)
        for (int b = 0; b <= 8; ++b) {
          const double alpha = r.middle + r.half_width * (a / 4.0 - 1);
          sampled = std::max(sampled, std::cos(cone.begin + (cone.end - cone.begin) * b / 8.0 + alpha));
        }
      CHECK(bound >= sampled - 1e-12);
    }
  });
}

TEST_CASE("an orientation range bounds a chord direction's cosine from below", "[trap][property]") {
  on_random_parts(100, [](const Trap_test_part& t, const std::vector<Support_cone>& cones, const Range& r,
                          const Orientation_range& range) {
    for (const Support_cone& cone : cones) {
      const double beta = cone.begin;
      const double bound = range.least_cosine(cone.begin_direction);
      const double exact = least_cosine_between(beta + r.middle - r.half_width, beta + r.middle + r.half_width);
      INFO(t.description << ", range " << r.middle << " +- " << r.half_width << ", direction " << beta);
      CHECK(bound <= exact + 1e-12);
      CHECK(bound >= exact - 1e-9);
      for (int a = 0; a <= 8; ++a) CHECK(bound <= std::cos(beta + r.middle + r.half_width * (a / 4.0 - 1)) + 1e-12);
    }
  });
}

TEST_CASE("an orientation range bounds the reaches an evaluation sees among a cone's chords", "[trap][property]") {
  // An evaluation turns the cone's end chords by alpha and takes their reaches as products (the distance
  // from C times the cosine): as a corner, the larger of each, or as a curve, whose low end is the end with
  // the smaller rear reach and the larger front one. Either way it sees a chord reaching at least the
  // smaller of the two ends' rear reaches and the larger of their front reaches, which least_reaches must
  // not exceed anywhere in the range.
  on_random_parts(200, [](const Trap_test_part& t, const std::vector<Support_cone>& cones, const Range& r,
                          const Orientation_range& range) {
    for (const Support_cone& cone : cones) {
      const Orientation_range::Reaches least = range.least_reaches(cone);
      INFO(t.description << ", range " << r.middle << " +- " << r.half_width << ", cone [" << cone.begin << ", "
                         << cone.end << "]: least " << least.behind << ", " << least.ahead);
      // As the evaluation computes them: the end's unit direction turned by alpha.
      const auto on_track = [&](const Support_cone::Unit& direction, double distance, double alpha) {
        return distance * (std::cos(alpha) * direction.x - std::sin(alpha) * direction.y);
      };
      // (0 both ways claims nothing.)
      for (int a = 0; a <= 8 && (least.behind > 0 || least.ahead > 0); ++a) {
        const double alpha = r.middle + r.half_width * (a / 4.0 - 1);
        const double behind = std::min(on_track(cone.begin_direction, cone.behind_at_begin, alpha),
                                       on_track(cone.end_direction, cone.behind_at_end, alpha));
        const double ahead = std::max(on_track(cone.begin_direction, cone.ahead_at_begin, alpha),
                                      on_track(cone.end_direction, cone.ahead_at_end, alpha));
        CHECK(least.behind <= behind);
        CHECK(least.ahead <= ahead);
      }
      // And no looser than the ends' least cosines over the range give.
      const double at_begin = least_cosine_between(cone.begin + r.middle - r.half_width, cone.begin + r.middle + r.half_width);
      const double at_end = least_cosine_between(cone.end + r.middle - r.half_width, cone.end + r.middle + r.half_width);
      if (at_begin > 1e-9 && at_end > 1e-9) {
        CHECK(least.behind >= std::min(cone.behind_at_begin * at_begin, cone.behind_at_end * at_end) * (1 - 1e-9));
        CHECK(least.ahead >= std::max(cone.ahead_at_begin * at_begin, cone.ahead_at_end * at_end) * (1 - 1e-9));
      }
    }
  });
}
