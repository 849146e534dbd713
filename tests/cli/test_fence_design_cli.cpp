// fence_design on real part files: the seed's example, symmetric parts,
// impossible constraints, JSON Lines.

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <sstream>

#include "run_command.h"

using partfeed::test::run_command;

namespace {

std::string part(const char* name) { return std::string(PARTFEED_DATA_DIR) + "/parts/" + name; }

nlohmann::json design_json(const std::vector<std::string>& arguments, int expected_status = 0) {
  std::vector<std::string> all = {"--format", "json"};
  all.insert(all.end(), arguments.begin(), arguments.end());
  const auto r = run_command(FENCE_DESIGN_BINARY, all);
  INFO(r.err);
  REQUIRE(r.status == expected_status);
  return nlohmann::json::parse(r.out);
}

}  // namespace

TEST_CASE("seed 000's example part gets a verified 4-fence design", "[cli][fence]") {
  const auto json = design_json({part("seed000_example.json")});
  CHECK(json["status"] == "designed");
  CHECK(json["verified"] == true);
  REQUIRE(json["fences"].size() == 4);
  for (const auto& fence : json["fences"]) {
    const double psi = fence["push_direction_deg"];
    CHECK(psi > 180.0);
    CHECK(psi < 360.0);
    CHECK(fence["wall"] == (psi > 270.0 ? "left" : "right"));
    CHECK(fence["fence_angle_deg"].get<double>() == Approx(psi - 270.0));
    CHECK(fence["tolerance_deg"].get<double>() > 10.0);
  }
  CHECK(json["final"]["symmetry_order"] == 1);
  // A count, named as one: "stable_orientations" is the list in the analysis and trap JSON.
  CHECK(json["stable_orientation_count"] == 4);
  CHECK_FALSE(json.contains("stable_orientations"));
}

TEST_CASE("the text table names walls, angles, tolerances and tail margins", "[cli][fence]") {
  const auto r = run_command(FENCE_DESIGN_BINARY, {part("seed000_example.json")});
  REQUIRE(r.status == 0);
  for (const char* word : {"fence angle f", "push direction", "tolerance", "tail margin", "left", "verified"})
    CHECK_THAT(r.out, Catch::Matchers::Contains(word));
}

TEST_CASE("symmetric parts are oriented up to symmetry", "[cli][fence]") {
  const auto square = design_json({part("square.json")});
  CHECK(square["status"] == "designed");
  CHECK(square["final"]["symmetry_order"] == 4);
  CHECK(square["fences"].size() == 1);
  const auto rectangle = design_json({part("rectangle_2x1.json")});
  CHECK(rectangle["final"]["symmetry_order"] == 2);
  CHECK(rectangle["fences"].size() >= 2);
}

TEST_CASE("impossible constraints give no_design and exit status 1", "[cli][fence]") {
  const auto json = design_json({"--min-tolerance", "60", part("seed000_example.json")}, 1);
  CHECK(json["status"] == "no_design");
  CHECK(json["verified"] == false);
  CHECK_THAT(json["reason"].get<std::string>(), Catch::Matchers::Contains("60"));
}

TEST_CASE("several parts give one JSON line each, in input order", "[cli][fence]") {
  const auto r = run_command(FENCE_DESIGN_BINARY, {"--format", "json", part("square.json"), part("seed000_example.json"),
                                                   part("rectangle_2x1.json")});
  REQUIRE(r.status == 0);
  std::istringstream lines(r.out);
  std::vector<std::string> names;
  for (std::string line; std::getline(lines, line);) names.push_back(nlohmann::json::parse(line)["part"]);
  CHECK(names == std::vector<std::string>{"square", "seed000_example", "rectangle_2x1"});
}

TEST_CASE("Monte Carlo noise reports the share of oriented parts", "[cli][fence]") {
  const auto json = design_json({"--noise-deg", "1", "--trials", "500", "--seed", "7", part("seed000_example.json")});
  CHECK(json["noise"]["trials"] == 500);
  CHECK(json["noise"]["share"].get<double>() > 0.99);
}

TEST_CASE("the check option verifies the seed's published design", "[cli][fence][check]") {
  // Seed 000's Fig. 3, met f4 = 30.0 first (MODEL.md section 3).
  const auto given = run_command(FENCE_DESIGN_BINARY, {"--check", "30,-41.9,-27.9,-57.2", part("seed000_example.json")});
  CHECK(given.status == 0);
  CHECK_THAT(given.out, Catch::Matchers::Contains("orients: every initial orientation leaves in orientation 3"));
  const auto centroid =
      run_command(FENCE_DESIGN_BINARY, {"--check", "30,-41.9,-27.9,-57.2", "--format", "json", part("seed000_example_centroid.json")});
  CHECK(centroid.status == 1);
  const auto json = nlohmann::json::parse(centroid.out);
  CHECK(json["status"] == "fails");
  CHECK(json["final_orientations"].empty());
  CHECK_THAT(json["verification"].get<std::string>(), Catch::Matchers::Contains("{1, 4}"));
  CHECK(run_command(FENCE_DESIGN_BINARY, {"--check", "30,abc", part("seed000_example.json")}).status == 2);
  CHECK(run_command(FENCE_DESIGN_BINARY, {"--check", "95", part("seed000_example.json")}).status == 2);
}
