#pragma once
// Seeded random parts for the trap property tests, and their outlines for
// the brute-force sweep.

#include <cstdint>
#include <string>
#include <vector>

#include "partfeed/part.h"
#include "support/random_parts.h"
#include "trap/safety_sweep.h"

namespace partfeed::test {

enum class Trap_part_family { convex, star, comb };

struct Trap_test_part {
  Part part;
  Trap_part_family family;
  std::string description;  // for INFO: family, seed, vertex count
};

// Part `index` of a reproducible suite: families in turn, centers of mass
// alternately the area centroid and a random point inside the hull.
Trap_test_part trap_test_part(std::uint64_t seed, std::size_t index);

// The part frame outline (C at the origin) that the sweep takes.
trap_check::Outline sweep_outline(const Part& part);

}  // namespace partfeed::test
