// Part: cleaning, orientation, exact centroid, and every rejection with the
// message that names the problem.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "partfeed/errors.h"
#include "partfeed/part.h"

using partfeed::Invalid_part;
using partfeed::Limit_exceeded;
using partfeed::Part;
using partfeed::Rational;
using partfeed::Rational_point;
using Catch::Matchers::Contains;

namespace {

std::vector<Rational_point> points(std::initializer_list<std::pair<int, int>> xy) {
  std::vector<Rational_point> v;
  for (auto [x, y] : xy) v.push_back({Rational(x), Rational(y)});
  return v;
}

}  // namespace

TEST_CASE("a clockwise outline is normalised to counter-clockwise", "[part]") {
  const Part part(points({{0, 0}, {0, 1}, {2, 1}, {2, 0}}));
  CHECK(part.input_was_clockwise());
  CHECK(part.area() == 2);
  REQUIRE(part.vertices().size() == 4);
  // Counter-clockwise: positive signed area of the stored order.
  Rational twice = 0;
  const auto& v = part.vertices();
  for (std::size_t i = 0; i < v.size(); ++i) twice += v[i].x * v[(i + 1) % 4].y - v[(i + 1) % 4].x * v[i].y;
  CHECK(twice == 4);
}

TEST_CASE("repeated and straight-on vertices are removed", "[part]") {
  const Part part(points({{0, 0}, {0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 1}, {0, 1}, {0, 0}}));
  CHECK(part.vertices().size() == 4);
  CHECK(part.removed_vertex_count() == 4);
}

TEST_CASE("the default center of mass is the exact area centroid", "[part]") {
  const Part part(points({{0, 0}, {1950, 0}, {1250, 3250}, {575, 3250}, {0, 2625}}));
  CHECK_FALSE(part.center_of_mass_given());
  // MODEL.md section 1: (835.0, 1451.6), not the given (650, 1300).
  CHECK(part.center_of_mass().x.get_d() == Approx(835.0).epsilon(1e-4));
  CHECK(part.center_of_mass().y.get_d() == Approx(1451.6).epsilon(1e-4));
  // L-shape: exact rational centroid.
  const Part l(points({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}));
  CHECK(l.center_of_mass().x == Rational(5, 6));
  CHECK(l.center_of_mass().y == Rational(5, 6));
}

TEST_CASE("a given center of mass is honoured", "[part]") {
  const Part part(points({{0, 0}, {1950, 0}, {1250, 3250}, {575, 3250}, {0, 2625}}), Rational_point{650, 1300});
  CHECK(part.center_of_mass_given());
  CHECK(part.center_of_mass().x == 650);
  CHECK(part.center_of_mass().y == 1300);
}

TEST_CASE("tiny and huge coordinates in one part work exactly", "[part]") {
  const Rational tiny("1/1000000000000000000000000000000");
  const Rational huge("1000000000000000000000000000000");
  const Part part({{0, 0}, {huge, 0}, {huge, tiny}, {0, tiny}});
  CHECK(part.area() == huge * tiny);
}

TEST_CASE("the diameter is right at any scale", "[part]") {
  // A 3-4-5 triangle scaled by powers of ten far beyond a double's range
  // both ways: squaring its coordinates in doubles would overflow to inf or
  // flush to 0; the diameter is 5 times the scale, to rounding.
  CHECK(Part(points({{0, 0}, {4, 0}, {0, 3}})).diameter() == 5);
  for (const int power : {-400, -200, -40, 40, 160, 200, 400}) {
    Rational scale = 1;
    mpz_class ten_to = 1;
    for (int k = 0; k < std::abs(power); ++k) ten_to *= 10;
    scale = power > 0 ? Rational(ten_to) : Rational(1) / Rational(ten_to);
    std::vector<Rational_point> triangle = points({{0, 0}, {4, 0}, {0, 3}});
    for (Rational_point& p : triangle) p = {p.x * scale, p.y * scale};
    const double expected = 5 * std::pow(10.0, power);  // inf beyond 1e308, 0 below 1e-324
    INFO("scaled by 1e" << power);
    if (std::isinf(expected) || expected == 0)
      CHECK(Part(triangle).diameter() == expected);
    else
      CHECK(Part(triangle).diameter() == Approx(expected).epsilon(1e-14));
  }
}

TEST_CASE("rejections name the problem", "[part]") {
  CHECK_THROWS_WITH(Part(points({{0, 0}, {1, 1}, {0, 0}})), Contains("2 distinct vertices"));
  CHECK_THROWS_WITH(Part(points({{0, 0}, {1, 0}, {2, 0}, {3, 0}})), Contains("collinear"));
  CHECK_THROWS_AS(Part(points({{0, 0}, {1, 0}, {2, 0}, {3, 0}})), Invalid_part);
  // Bow-tie: edges 0-1 and 2-3 cross.
  CHECK_THROWS_WITH(Part(points({{0, 0}, {2, 2}, {2, 0}, {0, 2}})), Contains("crosses itself") && Contains("edge 0-1") &&
                                                                        Contains("edge 2-3"));
  // Vertex 4 lies on edge 0-1.
  CHECK_THROWS_WITH(Part(points({{0, 0}, {4, 0}, {4, 4}, {3, 4}, {2, 0}, {1, 4}, {0, 4}})),
                    Contains("touches itself") && Contains("vertex 4") && Contains("edge 0-1"));
  // An hourglass whose waist vertex 5 repeats vertex 2 out of sequence.
  CHECK_THROWS_WITH(Part(points({{0, 0}, {4, 0}, {2, 2}, {4, 4}, {0, 4}, {2, 2}})),
                    Contains("vertex 5 repeats vertex 2"));
  // A repeat that lands on a straight-on vertex is a vertex on an edge once
  // that vertex is cleaned away.
  CHECK_THROWS_WITH(Part(points({{0, 0}, {2, 0}, {4, 0}, {4, 2}, {3, 1}, {2, 0}, {1, 1}, {0, 2}})),
                    Contains("vertex 5 (2, 0) lies on edge 0-2"));
  // A spike that doubles back.
  CHECK_THROWS_WITH(Part(points({{0, 0}, {2, 0}, {2, 2}, {2, 5}, {2, 3}, {0, 2}})), Contains("doubles back") &&
                                                                                          Contains("vertex 3"));
  const auto square = points({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  CHECK_THROWS_WITH(Part(square, Rational_point{3, 1}), Contains("outside the convex hull"));
  CHECK_THROWS_WITH(Part(square, Rational_point{2, 1}), Contains("boundary of the convex hull"));
  CHECK_THROWS_WITH(Part(square, Rational_point{2, 2}), Contains("exactly on vertex 2"));
}

TEST_CASE("limits are checked before any heavy work", "[part]") {
  partfeed::Part_limits limits;
  limits.max_vertices = 3;
  CHECK_THROWS_AS(Part(points({{0, 0}, {2, 0}, {2, 2}, {0, 2}}), std::nullopt, "", limits), Limit_exceeded);
  limits = partfeed::Part_limits();
  limits.max_coordinate_bits = 16;
  CHECK_THROWS_WITH(Part(points({{0, 0}, {100000, 0}, {0, 1}}), std::nullopt, "", limits), Contains("vertex 1"));
}
