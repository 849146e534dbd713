// F_safe on parts whose safe widths follow by hand.

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "partfeed/part.h"
#include "partfeed/part_reader.h"
#include "partfeed/safe_function.h"

using namespace partfeed;

namespace {

constexpr double degree = 3.14159265358979323846 / 180;

Part data_part(const char* name) { return load_part(std::string(PARTFEED_DATA_DIR) + "/parts/" + name); }

Part polygon(std::vector<Rational_point> outline, std::optional<Rational_point> com = std::nullopt) {
  return Part(std::move(outline), com);
}

// Half the extent along the track of the part turned by alpha: for a part
// symmetric about C every support segment reaches as far behind C as ahead,
// so the part crosses any gap up to that and falls beyond it.
double half_extent(const Part& part, double alpha_degrees) {
  double low = INFINITY, high = -INFINITY;
  const double c = std::cos(alpha_degrees * degree), s = std::sin(alpha_degrees * degree);
  for (const auto& v : part.vertices()) {
    const double x = Rational(v.x - part.center_of_mass().x).get_d();
    const double y = Rational(v.y - part.center_of_mass().y).get_d();
    low = std::min(low, c * x - s * y);
    high = std::max(high, c * x - s * y);
  }
  return 0.5 * (high - low);
}

}  // namespace

TEST_CASE("a part symmetric about its center of mass crosses gaps up to half its extent", "[trap][safe]") {
  for (const char* name : {"rectangle_2x1.json", "square.json", "hexagon.json"}) {
    const Part part = data_part(name);
    const Safe_function safe(part);
    for (double alpha = 0; alpha < 360; alpha += 7.5) {
      INFO(name << " at alpha " << alpha);
      CHECK(safe(alpha) == Approx(half_extent(part, alpha)).epsilon(1e-9));
    }
  }
  const Safe_function rectangle(data_part("rectangle_2x1.json"));
  CHECK(rectangle(0) == Approx(1.0));
  CHECK(rectangle(90) == Approx(0.5));
  CHECK(rectangle(45) == Approx(1.5 / std::sqrt(2.0)));
}

TEST_CASE("a rectangle with its center of mass off-center falls backward at the rear distance", "[trap][safe]") {
  // 4 x 1, C one unit from the rear end: every support segment reaches at
  // most 1 behind C, and the horizontal one reaches 3 ahead.
  const Part part = polygon({{0, 0}, {4, 0}, {4, 1}, {0, 1}}, Rational_point{1, Rational(1, 2)});
  const Safe_function safe(part);
  const Safe_value at_zero = safe.at(0);
  CHECK(at_zero.width == Approx(1.0));
  CHECK(at_zero.bound.kind == Safe_bound_kind::fall_backward);
  // Turned half a turn, the short end leads: it falls forward at 1.
  const Safe_value at_half_turn = safe.at(180);
  CHECK(at_half_turn.width == Approx(1.0));
  CHECK(at_half_turn.bound.kind == Safe_bound_kind::fall_forward);
}

TEST_CASE("a triangle with a high center of mass topples before it falls", "[trap][safe]") {
  // Apex up, C = (0, 6): the chord through C with slope m between the two
  // sides spans 4 / (1 + m) + 4 / (1 - m) = 8 / (1 - m^2) along the track,
  // least (8) when horizontal, while the part reaches 10 to either side.
  const Part part = polygon({{-10, 0}, {10, 0}, {0, 10}}, Rational_point{0, 6});
  const Safe_function safe(part);
  const Safe_value v = safe.at(0);
  CHECK(v.width == Approx(8.0).epsilon(1e-12));
  CHECK(v.bound.kind == Safe_bound_kind::topple);
  CHECK(safe.describe(v.bound).find("shortest chord") != std::string::npos);
  // Upside down (apex toward -y) the same chords are there: still 8.
  CHECK(safe(180) == Approx(8.0).epsilon(1e-12));
}

TEST_CASE("F_safe has period 180 degrees", "[trap][safe]") {
  for (const char* name : {"seed000_example.json", "fork.json", "crescent.json", "l_shape.json", "triangle.json"}) {
    const Safe_function safe(data_part(name));
    for (double alpha = 0; alpha < 180; alpha += 3.7) {
      INFO(name << " at alpha " << alpha);
      CHECK(safe(alpha + 180) == Approx(safe(alpha)).epsilon(1e-9));
    }
  }
}

TEST_CASE("F_safe refuses an orientation that is not finite", "[trap][safe]") {
  const Safe_function safe(data_part("triangle.json"));
  CHECK_THROWS_AS(safe.at(NAN), std::invalid_argument);
  CHECK_THROWS_AS(safe(INFINITY), std::invalid_argument);
  CHECK_THROWS_AS(safe(-INFINITY), std::invalid_argument);
}

TEST_CASE("the pieces of F_safe cover half a turn and name the bound at their middles", "[trap][safe]") {
  for (const char* name : {"seed000_example.json", "fork.json", "triangle.json", "crescent.json"}) {
    const Safe_function safe(data_part(name));
    const auto& pieces = safe.pieces();
    REQUIRE(!pieces.empty());
    CHECK(pieces.front().begin_degrees == 0);
    CHECK(pieces.back().end_degrees == 180);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      INFO(name << " piece " << i);
      if (i > 0) CHECK(pieces[i].begin_degrees == pieces[i - 1].end_degrees);
      if (i > 0) CHECK(pieces[i].bound != pieces[i - 1].bound);  // maximal: neighbours differ
      CHECK(pieces[i].end_degrees >= pieces[i].begin_degrees);
      if (pieces[i].end_degrees - pieces[i].begin_degrees > 1e-5) {
        const Safe_value middle = safe.at(0.5 * (pieces[i].begin_degrees + pieces[i].end_degrees));
        CHECK(middle.bound.kind == pieces[i].bound.kind);
      }
    }
    CHECK(safe.samples().size() == Safe_function::sample_count);
    CHECK(safe.samples()[100] == Approx(safe(100 * Safe_function::sample_step_degrees())));
  }
}

namespace {

// Whether the pieces name at()'s bound at `count` orientations spread evenly over [begin, end]; says where
// they do not.
bool pieces_name_the_bound(const Safe_function& safe, double begin, double end, std::size_t count) {
  const auto& pieces = safe.pieces();
  bool all = true;
  for (std::size_t k = 0; k < count; ++k) {
    const double alpha = begin + (end - begin) * (k + 0.5) / count;
    std::size_t piece = 0;
    while (piece + 1 < pieces.size() && pieces[piece].end_degrees <= alpha) ++piece;
    const Safe_bound bound = safe.at(alpha).bound, named = pieces[piece].bound;
    if (bound == named) continue;
    UNSCOPED_INFO("at " << alpha << " degrees " << safe.describe(bound) << ", but the piece says " << safe.describe(named));
    all = false;
  }
  return all;
}

}  // namespace

TEST_CASE("the pieces of long thin parts hold their bound between the samples too", "[trap][safe]") {
  // A heptagon and a nonagon, each with one vertex drawn out about 10^3
  // times (generated). Where the long vertex stands across the track, F_safe
  // is small and its bound changes within a fraction of a sample step: a
  // walk over the samples alone found 6 and 7 pieces, not 15 and 13, and
  // named the wrong bound at 29 and 11 of the orientations below. At 64
  // orientations per sample step, each now has its piece's bound.
  for (const char* name : {"needle_heptagon.json", "needle_nonagon.json"}) {
    const Safe_function safe(load_part(std::string(PARTFEED_TEST_DATA_DIR) + "/trap/" + name));
    const auto& pieces = safe.pieces();
    CHECK(pieces_name_the_bound(safe, 0, 180, 64 * Safe_function::sample_count));
    CHECK(pieces.size() > 12);
  }
}

TEST_CASE("the pieces keep a change of bound at a sample and within a detour narrower than the walk's spacing",
          "[trap][safe]") {
  // Two parts of a review. A comb with C in a notch, whose base vertices tie
  // exactly at 90 degrees, a sample: the walk found the change to one of
  // them just below 90 and lost the change back to the other at 90, so one
  // piece named the wrong vertex over 85 degrees. And an octagon with one
  // vertex drawn out 10^6 times, whose bound makes a detour of 3e-4 degrees
  // (falls forward over two vertices, then backward again) that the
  // shortcut at a hull edge skipped where F_safe changes fast.
  const Safe_function comb(load_part(std::string(PARTFEED_TEST_DATA_DIR) + "/trap/comb_break_at_sample.json"));
  CHECK(pieces_name_the_bound(comb, 0, 180, 64 * Safe_function::sample_count));
  for (const Safe_piece& piece : comb.pieces()) CHECK(piece.end_degrees > piece.begin_degrees);
  const Safe_function needle(load_part(std::string(PARTFEED_TEST_DATA_DIR) + "/trap/needle_detour.json"));
  CHECK(pieces_name_the_bound(needle, 108.8246, 108.8254, 4000));
}

TEST_CASE("F_safe of a small part far from the origin is that of the same part at the origin", "[trap][safe]") {
  // (A review's case.) 3e-10 across, its center of mass at (1/3, 1/7): each
  // vertex's difference from C cancels all but a few digits of the doubles
  // near (1/3, 1/7), so the lazy kernel's intervals for them are 1e-7 wide
  // until refined, and angles and distances taken from those intervals put
  // the star hull's break points 1e-7 off (some pieces empty, some out of
  // order). The same part translated to the origin, exactly, has tight ones.
  const Part far_part = load_part(std::string(PARTFEED_TEST_DATA_DIR) + "/trap/tiny_far_from_origin.json");
  const Rational_point& c = far_part.center_of_mass();
  std::vector<Rational_point> at_origin;
  for (const auto& v : far_part.vertices()) at_origin.push_back({v.x - c.x, v.y - c.y});
  const Part near_part(at_origin, Rational_point{0, 0});
  const Safe_function far_safe(far_part), near_safe(near_part);
  for (double alpha = 0.25; alpha < 180; alpha += 0.5) {
    INFO("alpha " << alpha);
    CHECK(far_safe(alpha) == Approx(near_safe(alpha)).epsilon(1e-12));
  }
  const auto far_outline = far_safe.star_hull_outline(), near_outline = near_safe.star_hull_outline();
  REQUIRE(far_outline.size() == near_outline.size());
  for (std::size_t k = 0; k < far_outline.size(); ++k) {
    INFO("star hull corner " << k);
    CHECK(far_outline[k][0] == Approx(near_outline[k][0]).margin(1e-24));
    CHECK(far_outline[k][1] == Approx(near_outline[k][1]).margin(1e-24));
  }
}

TEST_CASE("the star hull of a part with its center of mass outside the part", "[trap][safe]") {
  // The crescent's centroid lies in its notch: rays from C into the notch's
  // opening meet no boundary, and the star hull reaches C itself there.
  const Part part = data_part("crescent.json");
  const Safe_function safe(part);
  bool reaches_center = false;
  for (const auto& corner : safe.star_hull_outline())
    if (std::hypot(corner[0], corner[1]) < 1e-9) reaches_center = true;
  CHECK(reaches_center);
  for (double alpha = 0; alpha < 180; alpha += 5) CHECK(safe(alpha) > 0);
}

TEST_CASE("where the part falls over one hull vertex and then the next, the break is exact", "[trap][safe]") {
  // Seed 000's part falls (forward or backward) over a hull vertex for most
  // orientations; each change to the next vertex happens exactly when the
  // hull edge between them stands perpendicular to the track.
  const Part part = data_part("seed000_example.json");
  const Safe_function safe(part);
  int exact = 0;
  for (const auto& piece : safe.pieces()) {
    if (!piece.exact_begin) continue;
    ++exact;
    CHECK(piece.begin_degrees == Approx(piece.exact_begin->degrees()).margin(1e-12));
    // The rotated edge between the two vertices is vertical: find it.
    bool perpendicular = false;
    const auto& hull = part.hull();
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const Rational_point& a = hull[i];
      const Rational_point& b = hull[(i + 1) % hull.size()];
      const Direction turned = Direction(b.x - a.x, b.y - a.y) + *piece.exact_begin;
      if (turned == Direction(0, 1) || turned == Direction(0, -1)) perpendicular = true;
    }
    CHECK(perpendicular);
  }
  CHECK(exact >= 2);
}
