#include "trap/trap_test_parts.h"

#include <sstream>

namespace partfeed::test {

Trap_test_part trap_test_part(std::uint64_t seed, std::size_t index) {
  Rng rng(seed * 1'000'003 + index);
  const auto family = static_cast<Trap_part_family>(index % 3);
  std::vector<Rational_point> outline;
  switch (family) {
    case Trap_part_family::convex:
      outline = random_convex_polygon(rng, 12);
      break;
    case Trap_part_family::star:
      outline = random_star_polygon(rng, 4 + uniform_below(rng, 14));
      break;
    case Trap_part_family::comb:
      outline = random_comb_polygon(rng, 4);
      break;
  }
  std::optional<Rational_point> com;
  if (index % 2 == 1) com = random_point_inside_hull(rng, outline);
  std::ostringstream description;
  const char* names[] = {"convex", "star", "comb"};
  description << names[index % 3] << " part " << index << " (seed " << seed << ", " << outline.size() << " vertices, "
              << (com ? "random center of mass" : "area centroid") << ")";
  return {Part(outline, com), family, description.str()};
}

trap_check::Outline sweep_outline(const Part& part) {
  trap_check::Outline outline;
  for (const auto& v : part.vertices())
    outline.vertices.push_back(
        {Rational(v.x - part.center_of_mass().x).get_d(), Rational(v.y - part.center_of_mass().y).get_d()});
  return outline;
}

}  // namespace partfeed::test
