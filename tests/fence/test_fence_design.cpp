// Fence design on known parts: seed 000's example and its published design,
// symmetric parts, a single stable edge, constraints, tails, push plans.

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "partfeed/errors.h"
#include "partfeed/fence_design.h"
#include "partfeed/fence_report.h"
#include "partfeed/part.h"
#include "partfeed/part_reader.h"
#include "partfeed/push_function.h"
#include "support/fuzz_findings.h"

using namespace partfeed;

namespace {

Part data_part(const char* name) { return load_part(std::string(PARTFEED_DATA_DIR) + "/parts/" + name); }

Direction degrees(const char* decimal_text) {
  // Test-local exact decimal degrees, e.g. "228.1" = 2281/10.
  std::string s = decimal_text;
  const auto dot = s.find('.');
  if (dot == std::string::npos) return Direction::from_degrees(Rational(s));
  const std::string digits = s.substr(0, dot) + s.substr(dot + 1);
  mpz_class scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, s.size() - dot - 1);
  return Direction::from_degrees(Rational(mpz_class(digits), scale));
}

}  // namespace

TEST_CASE("seed 000's example part needs 4 fences and gets a verified design", "[fence]") {
  const Push_function push(data_part("seed000_example.json"));
  const Fence_design design = design_fences(push);
  REQUIRE(design.status == Fence_design::Status::designed);
  CHECK(design.fences.size() == 4);
  CHECK(design.verification.passed);
  CHECK(design.verification.final_orientations.size() == 1);
  // Robust: the simulated belt of MODEL.md needs tolerances of about 15 degrees.
  CHECK(design.smallest_margin_degrees > 15.0);
  for (const Fence& f : design.fences) {
    CHECK(f.tolerance_degrees >= design.smallest_margin_degrees);
    CHECK(f.tail_margin_degrees >= design.smallest_margin_degrees);
  }
}

TEST_CASE("no 3-fence design exists for seed 000's example part", "[fence]") {
  const Push_function push(data_part("seed000_example.json"));
  Fence_options options;
  options.max_fences = 3;
  CHECK_THROWS_AS(design_fences(push, options), Limit_exceeded);
  CHECK_THROWS_WITH(design_fences(push, options), Catch::Matchers::Contains("depth limit of 3 fences"));
}

TEST_CASE("the seed's published design orients the part with the given COM, not with the centroid", "[fence]") {
  const std::vector<Direction> psi = {degrees("300"), degrees("228.1"), degrees("242.1"), degrees("212.8")};
  const Push_function given(data_part("seed000_example.json"));
  const Fence_verification with_given_com = verify_fence_design(given, fences_at(psi));
  CHECK(with_given_com.passed);
  CHECK(with_given_com.final_orientations.size() == 1);
  const Push_function centroid(data_part("seed000_example_centroid.json"));
  const Fence_verification with_centroid = verify_fence_design(centroid, fences_at(psi));
  CHECK_FALSE(with_centroid.passed);
  CHECK_THAT(with_centroid.message, Catch::Matchers::Contains("leave in orientations"));
}

TEST_CASE("the verifier rejects a fence on the wrong wall or at 270 degrees", "[fence][verifier]") {
  const Push_function push(data_part("seed000_example.json"));
  auto fences = fences_at({degrees("300"), degrees("228.1"), degrees("242.1"), degrees("212.8")});
  fences[1].wall = Wall::left;
  CHECK_THAT(verify_fence_design(push, fences).message, Catch::Matchers::Contains("right wall"));
  auto perpendicular = fences_at({degrees("300"), degrees("270"), degrees("242.1"), degrees("212.8")});
  CHECK_THAT(verify_fence_design(push, perpendicular).message, Catch::Matchers::Contains("against the belt"));
  Fence_options limited;
  limited.max_fence_angle_degrees = 40;
  CHECK_FALSE(verify_fence_design(push, fences_at({degrees("300"), degrees("228.1"), degrees("242.1"), degrees("212.8")}),
                                  limited)
                  .passed);
}

TEST_CASE("symmetric parts are oriented up to their symmetry", "[fence]") {
  const Push_function square(data_part("square.json"));
  const Fence_design s = design_fences(square);
  CHECK(s.fences.size() == 1);
  CHECK(s.symmetry_order == 4);
  CHECK(s.verification.final_orientations.size() == 4);

  const Push_function rectangle(data_part("rectangle_2x1.json"));
  const Fence_design r = design_fences(rectangle);
  REQUIRE(r.status == Fence_design::Status::designed);
  CHECK(r.symmetry_order == 2);
  CHECK(r.verification.final_orientations.size() == 2);
  CHECK(r.verification.passed);

  const Push_function hexagon(data_part("hexagon.json"));
  CHECK(hexagon.symmetry_order() == 6);
  CHECK_FALSE(hexagon.symmetry_is_exact());
  const Fence_design h = design_fences(hexagon);
  CHECK(h.fences.size() == 1);
  CHECK(h.verification.passed);
}

TEST_CASE("a part with a single stable edge needs one fence", "[fence]") {
  const Push_function push(data_part("single_stable.json"));
  REQUIRE(push.size() == 1);
  const Fence_design design = design_fences(push);
  CHECK(design.fences.size() == 1);
  CHECK(design.verification.passed);
}

TEST_CASE("constraints that make a design impossible give no_design", "[fence]") {
  const Push_function push(data_part("seed000_example.json"));
  Fence_options options;
  options.min_tolerance_degrees = 60;
  const Fence_design design = design_fences(push, options);
  CHECK(design.status == Fence_design::Status::no_design);
  CHECK(design.fences.empty());
  CHECK_THAT(design.reason, Catch::Matchers::Contains("without that requirement the shortest design has 4 fences"));
}

TEST_CASE("the final edge can be chosen", "[fence]") {
  const Push_function push(data_part("seed000_example.json"));
  for (int edge = 1; edge <= 4; ++edge) {
    Fence_options options;
    options.final_edge = edge;
    const Fence_design design = design_fences(push, options);
    REQUIRE(design.status == Fence_design::Status::designed);
    CHECK(design.final_orientation == edge);
    CHECK(design.verification.final_orientations == std::vector<int>{edge});
  }
  Fence_options missing;
  missing.final_edge = 5;
  CHECK_THROWS_AS(design_fences(push, missing), Invalid_option);
}

TEST_CASE("tail lag and minimum tolerance are exceeded by every fence", "[fence]") {
  const Push_function push(data_part("seed000_example.json"));
  Fence_options options;
  options.tail_lag_degrees = 3;
  options.min_tolerance_degrees = 10;
  const Fence_design design = design_fences(push, options);
  REQUIRE(design.status == Fence_design::Status::designed);
  CHECK(design.verification.passed);
  for (const Fence& f : design.fences) {
    CHECK(f.tolerance_degrees > 10);
    CHECK(f.tail_margin_degrees > 10);
  }
}

TEST_CASE("fence friction and angle limits bound every fence", "[fence]") {
  const Push_function push(data_part("seed000_example.json"));
  Fence_options options;
  options.fence_friction = 0.3;  // |f| > 16.7 degrees
  options.max_fence_angle_degrees = 60;
  const Fence_design design = design_fences(push, options);
  REQUIRE(design.status == Fence_design::Status::designed);
  for (const Fence& f : design.fences) {
    CHECK(std::abs(f.fence_angle_degrees) - f.tolerance_degrees >= std::atan(0.3) * 180 / M_PI - 1e-9);
    CHECK(std::abs(f.fence_angle_degrees) + f.tolerance_degrees <= 60 + 1e-9);
  }
  Fence_options contradictory;
  contradictory.min_fence_angle_degrees = 50;
  contradictory.max_fence_angle_degrees = 40;
  CHECK_THROWS_AS(design_fences(push, contradictory), Invalid_option);
}

TEST_CASE("a push plan needs no more pushes than a fence design", "[fence][push-plan]") {
  const Push_function push(data_part("seed000_example.json"));
  Fence_options options;
  options.unconstrained = true;
  const Fence_design plan = design_fences(push, options);
  REQUIRE(plan.status == Fence_design::Status::designed);
  CHECK(plan.verification.passed);
  CHECK(plan.fences.size() <= 4);
  for (const Fence& f : plan.fences) CHECK(f.wall == Wall::none);
}

TEST_CASE("Monte Carlo fence noise is deterministic and small noise keeps parts oriented", "[fence][noise]") {
  const Push_function push(data_part("seed000_example.json"));
  const Fence_design design = design_fences(push);
  const auto a = simulate_fence_noise(push, design, Fence_options(), 2.0, 2000, 42);
  const auto b = simulate_fence_noise(push, design, Fence_options(), 2.0, 2000, 42);
  CHECK(a.oriented == b.oriented);
  CHECK(a.share() == 1.0);  // 2-degree errors against tolerances above 15 degrees
  const auto wild = simulate_fence_noise(push, design, Fence_options(), 40.0, 2000, 42);
  CHECK(wild.share() < 1.0);
}

TEST_CASE("a design as long as the depth limit is not lost to the bottleneck optimisation", "[fence]") {
  // The seed part needs 4 fences. With the limit at exactly 4, the
  // bisection's searches at thresholds no 4-fence design meets must stop at
  // 4 fences instead of reporting the limit (they used to throw).
  const Push_function push(data_part("seed000_example.json"));
  Fence_options options;
  options.max_fences = 4;
  const Fence_design design = design_fences(push, options);
  CHECK(design.status == Fence_design::Status::designed);
  CHECK(design.verification.passed);
}

TEST_CASE("the default depth limit grows with the part's number of stable orientations", "[fence]") {
  // A near-regular 70-gon (integer vertices on a circle, angles jittered by
  // up to a fifth of a sector, C at the centre): every edge is stable, and
  // a design needs about one fence per edge, more than a fixed limit of 64.
  const std::size_t n = 70;
  const double radius = 1e9;
  std::vector<Rational_point> outline;
  for (std::size_t k = 0; k < n; ++k) {
    const double angle = (static_cast<double>(k) + 0.2 * std::sin(1.7 * static_cast<double>(k))) * 2 * M_PI / n;
    outline.push_back({Rational(static_cast<long>(std::lround(radius * std::cos(angle)))),
                       Rational(static_cast<long>(std::lround(radius * std::sin(angle))))});
  }
  const Part part(outline, Rational_point{0, 0});
  const Push_function push(part);
  REQUIRE(push.size() == n);
  const Fence_design design = design_fences(push);
  REQUIRE(design.status == Fence_design::Status::designed);
  CHECK(design.verification.passed);
  CHECK(design.fences.size() > 64);
  CHECK(design.fences.size() <= 2 * n + 2);
  // The first fence's row lists all 70 orientations resting on it, longer
  // than the fixed 256-byte row buffer the table once had.
  CHECK_THAT(fence_design_text(part, push, design), Catch::Matchers::Contains("68, 69, 70\n"));

  Fence_options fixed_limit;
  fixed_limit.max_fences = 64;
  CHECK_THROWS_AS(design_fences(push, fixed_limit), Limit_exceeded);
}

TEST_CASE("a contact normal whose angle rounds to 0 degrees comes after one at 180 degrees", "[fence]") {
  // Found by fuzz_fence_design: a part 10^54 long has a contact normal just
  // below 360 degrees, which rounds to 0, right after one that rounds to
  // exactly 180. The search once took the first for a wrap of less than 180
  // degrees, left its angle at 0, and designed fences that did not orient.
  mpz_class long_side;
  mpz_ui_pow_ui(long_side.get_mpz_t(), 10, 54);
  const std::vector<Rational_point> outline{{10, 0}, {50, 9}, {-5, 9}, {-10, 0}, {-5, -6}, {0, Rational(-long_side)}};
  const Part part(outline);
  const Push_function push(part);
  REQUIRE(push.size() == 3);
  CHECK(push.stable_orientations()[1].contact_normal.radians() == M_PI);
  CHECK(push.stable_orientations()[2].contact_normal.radians() == 0.0);
  for (const bool unconstrained : {false, true}) {
    Fence_options options;
    options.unconstrained = unconstrained;
    const Fence_design design = design_fences(push, options);
    REQUIRE(design.status == Fence_design::Status::designed);
    CHECK(design.verification.passed);
    CHECK(design.verification.final_orientations.size() == 1);
  }
}

TEST_CASE("the saved fuzz findings get fence designs or clear refusals", "[fence][fuzz]") {
  // Among them: a part 10^54 long whose exact directions, turned and summed,
  // have coordinates beyond a double's range (the middle of a fence's
  // interval once converted them to doubles: infinity, and GMP aborted).
  const auto findings = test::saved_fuzz_findings(std::string(PARTFEED_TEST_DATA_DIR) + "/fuzz_regressions");
  REQUIRE(findings.size() >= 3);
  for (const auto& finding : findings) {
    INFO(finding.name);
    const Push_function push(finding.part);
    for (const bool unconstrained : {false, true}) {
      Fence_options options;
      options.unconstrained = unconstrained;
      options.max_states = 20'000;
      try {
        const Fence_design design = design_fences(push, options);
        if (design.status == Fence_design::Status::designed) CHECK(design.verification.passed);
      } catch (const Error&) {
        // A clear refusal (a limit) is an acceptable answer.
      }
    }
  }
}
