// The push function on seed 000's example part and on parts with known
// structure.

#include <catch2/catch.hpp>

#include "partfeed/part.h"
#include "partfeed/push_function.h"

using namespace partfeed;

namespace {

Part seed_part(bool given_com) {
  std::vector<Rational_point> v = {{0, 0}, {1950, 0}, {1250, 3250}, {575, 3250}, {0, 2625}};
  if (given_com) return Part(v, Rational_point{650, 1300});
  return Part(v);
}

}  // namespace

TEST_CASE("seed 000's example part: contact normals and probabilities", "[push]") {
  const Push_function push(seed_part(true));
  REQUIRE(push.size() == 4);
  const double normals[] = {12.15, 90, 180, 270};
  const double probabilities[] = {0.328, 0.054, 0.420, 0.199};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& s = push.stable_orientations()[i];
    CHECK(s.index == static_cast<int>(i + 1));
    CHECK(s.contact_normal.degrees() == Approx(normals[i]).margin(0.005));
    CHECK(s.probability == Approx(probabilities[i]).margin(0.001));
  }
  // Exact normals: (3250, 700) is the hull edge (1950,0)-(1250,3250) turned.
  CHECK(push.stable_orientations()[0].contact_normal == Direction(3250, 700));
  CHECK(push.stable_orientations()[2].contact_normal == Direction(-1, 0));
  CHECK(push.symmetry_order() == 1);
  double total = 0;
  for (const auto& s : push.stable_orientations()) total += s.probability;
  CHECK(total == Approx(1.0).margin(1e-12));
}

TEST_CASE("F on directions and arcs", "[push]") {
  const Push_function push(seed_part(true));
  // A direction inside basin 3 [92.2, 243.4) goes to 180 degrees.
  CHECK(push(Direction::from_degrees(Rational(150))) == Direction(-1, 0));
  // A basin boundary belongs to the basin it begins.
  CHECK(push.basin_index(push.maximum(2)) == 2);
  // The image of [100, 300) is the closed arc from 180 to 270.
  const Arc image = push.image(Arc(Direction::from_degrees(Rational(100)), Direction::from_degrees(Rational(300))));
  CHECK(image.begin() == Direction(-1, 0));
  CHECK(image.end() == Direction(0, -1));
  CHECK(push.image_indices(Arc::full_circle()).size() == 4);
  // An arc inside one basin maps to a point.
  CHECK(push.image_indices(Arc(Direction::from_degrees(Rational(100)), Direction::from_degrees(Rational(110)))).size() == 1);
  // An arc that wraps back into its first basin reaches every orientation.
  CHECK(push.image_indices(Arc(Direction::from_degrees(Rational(100)), Direction::from_degrees(Rational(95)))).size() == 4);
}

TEST_CASE("symmetry orders of exactly symmetric parts", "[push]") {
  const Push_function square(Part({{0, 0}, {2, 0}, {2, 2}, {0, 2}}));
  CHECK(square.symmetry_order() == 4);
  CHECK(square.symmetry_is_exact());
  const Push_function rectangle(Part({{0, 0}, {2, 0}, {2, 1}, {0, 1}}));
  CHECK(rectangle.symmetry_order() == 2);
  CHECK(rectangle.symmetry_is_exact());
}
