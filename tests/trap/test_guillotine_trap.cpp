// Guillotine trap designs on the example parts: infeasibility reasons,
// verified designs, options, and the check on traps made wrong on purpose.

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <utility>

#include "partfeed/errors.h"
#include "partfeed/guillotine_trap.h"
#include "partfeed/part_reader.h"
#include "partfeed/trap_drawing.h"
#include "support/fuzz_findings.h"

using namespace partfeed;

namespace {

struct Example {
  Part part;
  Push_function push;
  Safe_function safe;
  explicit Example(const char* name)
      : part(load_part(std::string(PARTFEED_DATA_DIR) + "/parts/" + name)), push(part), safe(part) {}
  Trap_design design(Trap_options options = {}) const { return design_guillotine_trap(part, push, safe, options); }
};

}  // namespace

TEST_CASE("parallel stable edges cannot be told apart by a guillotine trap", "[trap][design]") {
  const Example rectangle("rectangle_2x1.json");
  for (int j = 1; j <= 4; ++j) {
    Trap_options options;
    options.orientation = j;
    const Trap_design d = rectangle.design(options);
    CHECK(d.status == Trap_status::no_trap);
    CHECK(d.reason == No_trap_reason::parallel_stable_edges);
    CHECK(d.parallel_to == (j + 1) % 4 + 1);
    CHECK(d.message.find("parallel") != std::string::npos);
  }
  const Trap_design any = rectangle.design();
  CHECK(any.status == Trap_status::no_trap);
  CHECK(any.message.find("no stable orientation can be fed") != std::string::npos);
}

TEST_CASE("a part with one stable orientation needs no trap", "[trap][design]") {
  const Example single("single_stable.json");
  const Trap_design d = single.design();
  CHECK(d.status == Trap_status::no_trap);
  CHECK(d.reason == No_trap_reason::single_orientation);
}

TEST_CASE("seed 000's example part: a verified trap for its most probable feedable orientation", "[trap][design]") {
  const Example seed("seed000_example.json");
  const Trap_design d = seed.design();
  REQUIRE(d.status == Trap_status::designed);
  CHECK(d.verified);
  CHECK(d.orientations.size() == 4);
  const Guillotine_trap& trap = d.trap;
  CHECK(trap.phi_degrees > 0);
  CHECK(trap.phi_degrees < 180);
  CHECK(trap.width_tolerance() > 0);
  CHECK(trap.phi_tolerance_degrees() > 0);
  CHECK(trap.opening_length() >= trap.width);
  for (const auto& o : d.orientations) {
    INFO("orientation " << o.index);
    CHECK(o.passes == (o.index == d.preferred));
    CHECK(o.safe_width == Approx(seed.safe(o.alpha_degrees + 90 - trap.phi_degrees)));
    // The sweep's bounds bracket the safe width.
    CHECK(o.sweep_width_lower <= o.safe_width + 1e-6);
    CHECK(o.sweep_width_upper >= o.safe_width - 1e-6);
  }
  // No orientation that can be fed is more probable than the one chosen.
  for (const auto& o : d.orientations) {
    if (o.probability <= d.orientations[static_cast<std::size_t>(d.preferred - 1)].probability) continue;
    Trap_options options;
    options.orientation = o.index;
    CHECK(seed.design(options).status == Trap_status::no_trap);
  }
}

TEST_CASE("every orientation of the triangle and the fork either gets a verified trap or a reason",
          "[trap][design]") {
  for (const char* name : {"triangle.json", "fork.json", "seed000_example.json", "l_shape.json", "crescent.json"}) {
    const Example e(name);
    for (const auto& s : e.push.stable_orientations()) {
      Trap_options options;
      options.orientation = s.index;
      const Trap_design d = e.design(options);
      INFO(name << " orientation " << s.index << ": " << d.message);
      CHECK(d.preferred == s.index);
      if (d.status == Trap_status::designed) {
        CHECK(d.verified);
        CHECK(check_guillotine_trap(e.part, e.push, d.trap.phi_degrees, d.trap.width).feeds(s.index));
      } else {
        CHECK(d.reason != No_trap_reason::none);
        CHECK(!d.message.empty());
      }
    }
  }
}

TEST_CASE("an orientation that the part's mirror symmetry keeps gets the cut below 90 degrees", "[trap][design]") {
  // The mirror turns a trap at phi into one at 180 - phi that feeds as well:
  // which of the two the search met first turned on the last bits of F_safe
  // (the triangle on its base got 149.04 degrees; with the support cones'
  // end chords rounded differently, the fork got 153.75 instead of 26.25).
  for (const auto& [name, orientation] : {std::pair<const char*, int>{"triangle.json", 3}, {"fork_pointed.json", 1}}) {
    const Example e(name);
    Trap_options options;
    options.orientation = orientation;
    const Trap_design d = e.design(options);
    INFO(name << " orientation " << orientation << ": " << d.message);
    REQUIRE(d.status == Trap_status::designed);
    CHECK(d.trap.phi_degrees < 90);
    CHECK(check_guillotine_trap(e.part, e.push, 180 - d.trap.phi_degrees, d.trap.width).feeds(orientation));
  }
}

TEST_CASE("the minimum trap angle and gap mode restrict phi", "[trap][design]") {
  const Example triangle("triangle.json");
  Trap_options gap;
  gap.gap_only = true;
  for (const auto& s : triangle.push.stable_orientations()) {
    gap.orientation = s.index;
    const Trap_design d = triangle.design(gap);
    if (d.status == Trap_status::designed) {
      CHECK(d.trap.phi_degrees == 90);
      CHECK(d.trap.phi_min_degrees == 90);
      CHECK(d.trap.phi_max_degrees == 90);
    }
  }
  Trap_options steep;
  steep.min_trap_angle_degrees = 60;
  for (const auto& s : triangle.push.stable_orientations()) {
    steep.orientation = s.index;
    const Trap_design d = triangle.design(steep);
    if (d.status != Trap_status::designed) continue;
    CHECK(d.trap.phi_degrees >= 60);
    CHECK(d.trap.phi_degrees <= 120);
    CHECK(d.trap.phi_min_degrees >= 60 - 1e-9);
    CHECK(d.trap.phi_max_degrees <= 120 + 1e-9);
  }
}

TEST_CASE("trap options out of range are rejected naming the option", "[trap][design]") {
  const Example triangle("triangle.json");
  Trap_options options;
  options.orientation = 4;
  CHECK_THROWS_AS(triangle.design(options), Invalid_option);
  CHECK_THROWS_WITH(triangle.design(options), Catch::Matchers::Contains("numbered 1 to 3"));
  options.orientation = -1;
  CHECK_THROWS_AS(triangle.design(options), Invalid_option);
  options.orientation = 0;
  options.min_trap_angle_degrees = 90;
  CHECK_THROWS_WITH(triangle.design(options), Catch::Matchers::Contains("minimum trap angle"));
  options.min_trap_angle_degrees = std::nan("");
  CHECK_THROWS_AS(triangle.design(options), Invalid_option);
}

TEST_CASE("the trap check rejects a trap wider than the preferred orientation's safe width", "[trap][checker]") {
  const Example seed("seed000_example.json");
  const Trap_design d = seed.design();
  REQUIRE(d.status == Trap_status::designed);
  CHECK(check_guillotine_trap(seed.part, seed.push, d.trap.phi_degrees, d.trap.width).feeds(d.preferred));
  CHECK_FALSE(
      check_guillotine_trap(seed.part, seed.push, d.trap.phi_degrees, d.trap.width_max * 1.01).feeds(d.preferred));
  // Narrower than the strongest other orientation's safe width: it passes too.
  CHECK_FALSE(
      check_guillotine_trap(seed.part, seed.push, d.trap.phi_degrees, d.trap.width_min * 0.99).feeds(d.preferred));
}

TEST_CASE("a fork whose tines and handle rest on opposite sides of the cut gets the physical-rule report",
          "[trap][design][physical]") {
  // data/parts/fork.json has a rectangular hull: its stable edges come in
  // parallel pairs and no trap exists. With a pointed handle, orientation 1
  // (resting on the tines' ends) can be fed; lying on its side (2 and 3) the
  // part is rejected by the seed's rule, but its tines and handle rest on the
  // two sides of the cut and hold the center of mass up (a tripod), at cuts
  // steeper than about 22.3 degrees. The middle of the default range that
  // feeds (10 to 42 degrees) is such, and its trap does not work in
  // practice: the designer moves toward the cut of largest lead, at the
  // range's end, until the physical rule agrees, and clips the range there
  // (a black-box review; it had returned the middle, with the warning).
  // From 30 degrees up none agrees: the design carries the report.
  const Example fork("fork_pointed.json");
  const Trap_design d = fork.design();
  REQUIRE(d.status == Trap_status::designed);
  CHECK(d.preferred == 1);
  CHECK(d.verified);
  CHECK(d.physical_disagreements.empty());
  CHECK(d.trap.phi_max_degrees < 22.5);
  for (double phi = d.trap.phi_min_degrees; phi <= d.trap.phi_max_degrees; phi += 0.25) {
    INFO("phi " << phi);
    const Trap_check check = check_guillotine_trap(fork.part, fork.push, phi, d.trap.width);
    CHECK(check.feeds(1));
    for (const auto& o : check.orientations)
      if (o.index != 1) CHECK_FALSE(o.physically_carried);
  }
  Trap_options steep;
  steep.min_trap_angle_degrees = 30;
  const Trap_design carried = fork.design(steep);
  REQUIRE(carried.status == Trap_status::designed);
  CHECK(carried.verified);
  CHECK(carried.physical_disagreements == std::vector<int>{2, 3});
  for (const auto& o : carried.orientations) CHECK(o.physically_carried == true);

  const Example plain_fork("fork.json");
  for (const auto& s : plain_fork.push.stable_orientations()) {
    Trap_options options;
    options.orientation = s.index;
    CHECK(plain_fork.design(options).reason == No_trap_reason::parallel_stable_edges);
  }
}

TEST_CASE("a part too large or too small for products of doubles is refused with its reach", "[trap][design][limits]") {
  // seed 000's example part scaled by 10^160 (its squares overflow: the
  // brute-force check's cross products would be infinite), by 10^200, by
  // 10^-160 and by 10^-400 (below the least double); at 10^100 it is
  // designed as at scale 1.
  const Part example = load_part(std::string(PARTFEED_DATA_DIR) + "/parts/seed000_example.json");
  const auto scaled = [&](const char* factor) {
    const Rational k = parse_rational(factor);
    std::vector<Rational_point> outline;
    for (const auto& v : example.vertices()) outline.push_back({v.x * k, v.y * k});
    const Rational_point& c = example.center_of_mass();
    return Part(outline, Rational_point{c.x * k, c.y * k});
  };
  for (const char* factor : {"1e160", "1e200", "1e-160", "1e-400"}) {
    INFO("scaled by " << factor);
    const Part part = scaled(factor);
    const Push_function push(part);
    const Safe_function safe(part);
    CHECK_THROWS_AS(design_guillotine_trap(part, push, safe), Limit_exceeded);
    CHECK_THROWS_WITH(design_guillotine_trap(part, push, safe),
                      Catch::Matchers::Contains("from its center of mass") && Catch::Matchers::Contains("scale its coordinates"));
  }
  const Part large = scaled("1e100");
  const Push_function push(large), example_push(example);
  const Trap_design design = design_guillotine_trap(large, push, Safe_function(large));
  const Trap_design reference = design_guillotine_trap(example, example_push, Safe_function(example));
  REQUIRE(design.status == Trap_status::designed);
  CHECK(design.verified);
  CHECK(design.preferred == reference.preferred);
  CHECK(design.trap.phi_degrees == Approx(reference.trap.phi_degrees).margin(1e-6));
  CHECK(design.trap.width / 1e100 == Approx(reference.trap.width).epsilon(1e-9));
  // Its drawing is refused: a viewer reads the SVG's numbers as single floats.
  CHECK_THROWS_AS(trap_design_svg(large, Safe_function(large), design), Limit_exceeded);
}

TEST_CASE("a part too long for its width to resolve in doubles is refused with its ratio", "[trap][design][limits]") {
  // Found by fuzz_guillotine_trap (tests/data/fuzz_regressions/): 10^31 long,
  // 10 wide. Its fence analysis is exact and works; safe widths are not.
  const Rational long_side("10555555555555555555555555555555");
  const Part part({{0, 0}, {long_side, 0}, {10, 10}, {0, 10}}, Rational_point{20, 5});
  const Push_function push(part);
  const Safe_function safe(part);
  Trap_options options;
  options.orientation = 2;
  CHECK_THROWS_AS(design_guillotine_trap(part, push, safe, options), Limit_exceeded);
  CHECK_THROWS_WITH(design_guillotine_trap(part, push, safe, options),
                    Catch::Matchers::Contains("times as long as it is wide"));
  // A long rectangle's stable edges are parallel pairs: that exact answer
  // comes first, whatever its proportions.
  const Rational tiny = parse_rational("1e-30");
  const Part sliver({{0, 0}, {long_side, 0}, {long_side, tiny}, {0, tiny}});
  const Push_function sliver_push(sliver);
  CHECK(design_guillotine_trap(sliver, sliver_push, Safe_function(sliver)).reason ==
        No_trap_reason::parallel_stable_edges);
}

TEST_CASE("the saved fuzz findings get trap designs or clear refusals", "[trap][fuzz]") {
  // As the trap harness checks them. Among them: a part 10^31 long, which
  // trap design refuses with Limit_exceeded, and whose rear reaches round
  // below 0 (F_safe once cast them to bucket indices: undefined behaviour
  // that only clang's UBSan, in scripts/fuzz.sh, reports; GCC's
  // -fsanitize=undefined does not check float casts). And a hexagon with a
  // needle 1.18e8 long, whose design the brute-force check once rejected
  // (its direct test passed a cut 4680 wider than orientation 2's F_safe,
  // which falls inside a piece between two sampled lines), so that the
  // designer stopped with an internal error.
  const auto findings = test::saved_fuzz_findings(std::string(PARTFEED_TEST_DATA_DIR) + "/fuzz_regressions");
  REQUIRE(findings.size() >= 4);
  for (const auto& finding : findings) {
    INFO(finding.name);
    const Push_function push(finding.part);
    const Safe_function safe(finding.part);
    for (double width : safe.samples()) CHECK((std::isfinite(width) && width >= 0));
    try {
      const Trap_design design = design_guillotine_trap(finding.part, push, safe);
      if (design.status == Trap_status::designed)
        CHECK(design.verified);
      else
        CHECK_FALSE(design.message.empty());
    } catch (const Error&) {
      // A clear refusal (a limit) is an acceptable answer.
    }
  }
}
