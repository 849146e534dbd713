// --analyze on seed 000's example part, as text and as JSON, in both tools.

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "run_command.h"

using partfeed::test::run_command;

namespace {

const std::string seed_part = std::string(PARTFEED_DATA_DIR) + "/parts/seed000_example.json";

}  // namespace

TEST_CASE("the analysis JSON gives the seed part's stable orientations", "[cli][analyze]") {
  for (const char* binary : {FENCE_DESIGN_BINARY, GUILLOTINE_TRAP_BINARY}) {
    const auto r = run_command(binary, {"--analyze", "--format", "json", seed_part});
    REQUIRE(r.status == 0);
    CHECK(r.err.empty());
    const auto json = nlohmann::json::parse(r.out);
    CHECK(json["part"] == "seed000_example");
    CHECK(json["symmetry_order"] == 1);
    const auto& stable = json["stable_orientations"];
    REQUIRE(stable.size() == 4);
    const double normals[] = {12.15, 90, 180, 270};
    const double probabilities[] = {0.328, 0.054, 0.420, 0.199};
    for (std::size_t i = 0; i < 4; ++i) {
      CHECK(stable[i]["index"] == static_cast<int>(i + 1));
      CHECK(stable[i]["contact_normal_deg"].get<double>() == Approx(normals[i]).margin(0.005));
      CHECK(stable[i]["probability"].get<double>() == Approx(probabilities[i]).margin(0.001));
    }
    CHECK(stable[0]["contact_normal_exact"] == nlohmann::json::array({"65", "14"}));
    // The edge the part rests on, exact, as a pair of points.
    CHECK(stable[0]["edge"] == nlohmann::json::parse(R"([["1950", "0"], ["1250", "3250"]])"));
    CHECK(json["hull"].size() == 5);
  }
}

TEST_CASE("the analysis table is readable", "[cli][analyze]") {
  const auto r = run_command(FENCE_DESIGN_BINARY, {"--analyze", seed_part});
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Matchers::Contains("12.1549") && Catch::Matchers::Contains("symmetry order 1") &&
                        Catch::Matchers::Contains("(650.000000, 1300.000000) (given)"));
}

TEST_CASE("several parts give JSON Lines in input order", "[cli][analyze]") {
  const std::string square = std::string(PARTFEED_DATA_DIR) + "/parts/square.json";
  const auto r = run_command(FENCE_DESIGN_BINARY, {"--analyze", "--format", "json", square, seed_part});
  REQUIRE(r.status == 0);
  const auto newline = r.out.find('\n');
  CHECK(nlohmann::json::parse(r.out.substr(0, newline))["symmetry_order"] == 4);
  CHECK(nlohmann::json::parse(r.out.substr(newline + 1))["part"] == "seed000_example");
}

TEST_CASE("help succeeds", "[cli]") {
  CHECK(run_command(FENCE_DESIGN_BINARY, {"--help"}).status == 0);
  CHECK(run_command(GUILLOTINE_TRAP_BINARY, {"--help"}).status == 0);
}
