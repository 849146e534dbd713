// guillotine_trap on real part files: the seed's example, parallel stable
// edges, a single stable edge, --orientation, --gap, --min-trap-angle, JSON
// Lines, the physical-rule report and --svg.

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.h"
#include "scratch_folder.h"
#include "support/svg_inspection.h"

using namespace partfeed::test;

namespace {

constexpr double pi = 3.14159265358979323846;

std::string part(const char* name) { return std::string(PARTFEED_DATA_DIR) + "/parts/" + name; }

nlohmann::json trap_json(const std::vector<std::string>& arguments, int expected_status = 0) {
  std::vector<std::string> all = {"--format", "json"};
  all.insert(all.end(), arguments.begin(), arguments.end());
  const auto r = run_command(GUILLOTINE_TRAP_BINARY, all);
  INFO(r.err);
  REQUIRE(r.status == expected_status);
  REQUIRE(std::count(r.out.begin(), r.out.end(), '\n') == 1);
  return nlohmann::json::parse(r.out);
}

const nlohmann::json& orientation(const nlohmann::json& design, int index) {
  for (const auto& o : design["stable_orientations"])
    if (o["index"] == index) return o;
  FAIL("no stable orientation " << index);
  throw;  // not reached
}

// What every designed trap must satisfy, whatever the part.
void check_designed(const nlohmann::json& json) {
  REQUIRE(json["status"] == "designed");
  CHECK(json["verified"] == true);
  const auto& trap = json["trap"];
  REQUIRE(trap.is_object());
  const double phi = trap["phi_deg"], width = trap["width"];
  const double phi_lo = trap["phi_range_deg"][0], phi_hi = trap["phi_range_deg"][1];
  const double width_lo = trap["width_range"][0], width_hi = trap["width_range"][1];
  // phi lies in (0, 180); rounded to 6 decimals, a cut at the open end reads 0 or 180.
  CHECK(phi >= 0.0);
  CHECK(phi <= 180.0);
  CHECK(phi_lo <= phi);
  CHECK(phi <= phi_hi);
  CHECK(width_lo < width);
  CHECK(width <= width_hi);
  if (std::sin(phi * pi / 180) > 0.01)
    CHECK(trap["opening_length"].get<double>() == Approx(width / std::sin(phi * pi / 180)).epsilon(1e-6));
  else
    CHECK(trap["opening_length"].get<double>() > 100 * width);
  const int preferred = json["preferred"];
  double strongest_other = 0;
  for (const auto& o : json["stable_orientations"]) {
    const bool is_preferred = o["index"] == preferred;
    INFO("orientation " << o["index"]);
    CHECK(o["passes"] == is_preferred);
    const double safe = o["safe_width"];
    if (is_preferred) {
      CHECK(safe >= width);
      CHECK(safe == Approx(width_hi).epsilon(1e-9));
    } else {
      CHECK(safe < width);
      strongest_other = std::max(strongest_other, safe);
    }
  }
  if (json["stable_orientations"].size() > 1) CHECK(strongest_other == Approx(width_lo).epsilon(1e-9));
}

}  // namespace

TEST_CASE("seed 000's example part gets a verified trap that feeds its most probable orientation", "[cli][trap]") {
  const auto json = trap_json({part("seed000_example.json")});
  CHECK(json["part"] == "seed000_example");
  check_designed(json);
  for (const char* key : {"part", "status", "preferred", "stable_orientations", "trap", "verified"}) CHECK(json.contains(key));
  for (const char* key : {"phi_deg", "width", "phi_range_deg", "width_range"}) CHECK(json["trap"].contains(key));
  REQUIRE(json["stable_orientations"].size() == 4);
  for (const auto& o : json["stable_orientations"])
    for (const char* key : {"index", "contact_normal_deg", "alpha_deg", "probability", "safe_width", "passes"})
      CHECK(o.contains(key));
  // Orientation 3 (contact normal 180, probability 0.42) is the most probable
  // and can be fed; alpha = 270 - contact normal.
  CHECK(json["preferred"] == 3);
  CHECK(json["feed_rate"].get<double>() == Approx(0.42009).margin(1e-5));
  CHECK(orientation(json, 3)["alpha_deg"].get<double>() == Approx(90.0));
  CHECK(orientation(json, 1)["alpha_deg"].get<double>() == Approx(270.0 - 12.154942).margin(1e-5));
  CHECK(orientation(json, 4)["alpha_deg"].get<double>() == Approx(0.0));
  // Orientations 2 and 4 rest on parallel edges (the outline's top and
  // base): F_safe has period 180 degrees, so their safe widths agree.
  CHECK(orientation(json, 2)["safe_width"].get<double>() ==
        Approx(orientation(json, 4)["safe_width"].get<double>()).epsilon(1e-9));
  // No gap trap feeds orientation 3 (see the --gap case), so the cut is oblique.
  CHECK(std::abs(json["trap"]["phi_deg"].get<double>() - 90.0) > 1.0);
  CHECK(json["trap"]["phi_tolerance_deg"].get<double>() > 1.0);
  CHECK(json["physical_disagreements"].empty());
}

TEST_CASE("the text table lists every orientation and the trap with its tolerances", "[cli][trap]") {
  const auto r = run_command(GUILLOTINE_TRAP_BINARY, {part("seed000_example.json")});
  INFO(r.err);
  REQUIRE(r.status == 0);
  for (const char* word : {"contact normal", "alpha on track", "probability", "safe width", "passes (fed)", "falls",
                           "trap: phi = ", "feeds for phi in [", "width g = ", "feeds for g in (",
                           "opening along the track g / sin(phi) = ", "verified by brute-force sweep"})
    CHECK_THAT(r.out, Catch::Matchers::Contains(word));
  CHECK(count(r.out, " falls") == 3);
  CHECK(count(r.out, "passes") == 2);  // the table's "passes (fed)" and the verification line
}

TEST_CASE("option --gap: a gap trap, with safe widths checked by hand", "[cli][trap]") {
  // phi = 90: F_safe(alpha_j) itself. Resting on its base (orientation 4,
  // alpha 0) the part reaches 650 behind its center of mass (650, 1300) and
  // the chord through it along the track reaches 1020 ahead: F_safe = 650.
  // Orientation 2 rests on the parallel top edge: 650 too. Orientation 3
  // (alpha 90) reaches 1300 ahead and 1950 behind along its chord: 1300.
  // Orientation 1 beats them all, so it is the one a gap can feed.
  const auto json = trap_json({"--gap", part("seed000_example.json")});
  check_designed(json);
  CHECK(json["gap_only"] == true);
  CHECK(json["trap"]["phi_deg"].get<double>() == 90.0);
  CHECK(json["trap"]["phi_range_deg"] == nlohmann::json::array({90.0, 90.0}));
  CHECK(json["preferred"] == 1);
  CHECK(orientation(json, 4)["safe_width"].get<double>() == Approx(650.0).epsilon(1e-9));
  CHECK(orientation(json, 2)["safe_width"].get<double>() == Approx(650.0).epsilon(1e-9));
  CHECK(orientation(json, 3)["safe_width"].get<double>() == Approx(1300.0).epsilon(1e-9));
  CHECK(json["trap"]["width_range"][0].get<double>() == Approx(1300.0).epsilon(1e-9));
  CHECK(json["trap"]["opening_length"].get<double>() == Approx(json["trap"]["width"].get<double>()));

  // Asking a gap for orientation 3 fails: 1 has the wider safe width at phi = 90.
  const auto three = trap_json({"--gap", "--orientation", "3", part("seed000_example.json")}, 1);
  CHECK(three["status"] == "no_trap");
  CHECK(three["reason"] == "no_separating_shift");
  CHECK(three["trap"].is_null());
  CHECK(three["best_phi_deg"].get<double>() == 90.0);
  CHECK(three["best_shortfall"].get<double>() ==
        Approx(1300.0 - orientation(json, 1)["safe_width"].get<double>()).epsilon(1e-9));
  CHECK(orientation(three, 3)["safe_width"].get<double>() == Approx(1300.0).epsilon(1e-9));
  CHECK_THAT(three["message"].get<std::string>(), Catch::Matchers::Contains("falls short"));
}

TEST_CASE("option --min-trap-angle keeps phi and its range within the allowed angles", "[cli][trap]") {
  for (const char* limit : {"30", "60", "89.5"}) {
    INFO("--min-trap-angle " << limit);
    const double low = std::stod(limit);
    const auto json = trap_json({"--min-trap-angle", limit, part("seed000_example.json")});
    check_designed(json);
    CHECK(json["min_trap_angle_deg"].get<double>() == low);
    CHECK(json["trap"]["phi_deg"].get<double>() >= low - 1e-9);
    CHECK(json["trap"]["phi_deg"].get<double>() <= 180 - low + 1e-9);
    CHECK(json["trap"]["phi_range_deg"][0].get<double>() >= low - 1e-9);
    CHECK(json["trap"]["phi_range_deg"][1].get<double>() <= 180 - low + 1e-9);
  }
  // Without a limit the seed's design puts phi at about 125.2 degrees; 60
  // allows at most 120, so the design moves.
  const auto free = trap_json({part("seed000_example.json")});
  const auto limited = trap_json({"--min-trap-angle", "60", part("seed000_example.json")});
  CHECK(free["trap"]["phi_deg"].get<double>() > 120.0);
  CHECK(limited["trap"]["phi_deg"].get<double>() <= 120.0 + 1e-9);
  // The triangle's orientation 3 is best fed by a cut along the track; a limit keeps it out.
  const auto triangle = trap_json({"--orientation", "3", "--min-trap-angle", "10", part("triangle.json")});
  check_designed(triangle);
  CHECK(triangle["trap"]["phi_deg"].get<double>() >= 10.0);
  CHECK(triangle["trap"]["phi_deg"].get<double>() <= 170.0);
}

TEST_CASE("option --orientation J: every stable orientation of several parts is designed or refused, never an error",
          "[cli][trap]") {
  struct Case {
    const char* file;
    int orientations;
  };
  for (const Case& c : {Case{"seed000_example.json", 4}, Case{"triangle.json", 3}, Case{"l_shape.json", 3},
                        Case{"crescent.json", 3}, Case{"fork.json", 4}}) {
    for (int j = 1; j <= c.orientations; ++j) {
      INFO(c.file << " --orientation " << j);
      const auto r = run_command(GUILLOTINE_TRAP_BINARY, {"--format", "json", "--orientation", std::to_string(j), part(c.file)});
      INFO(r.err);
      REQUIRE((r.status == 0 || r.status == 1));
      const auto json = nlohmann::json::parse(r.out);
      CHECK(json["preferred"] == j);
      CHECK(json["orientation_requested"] == true);
      CHECK(json["stable_orientations"].size() == static_cast<std::size_t>(c.orientations));
      if (r.status == 0)
        check_designed(json);
      else
        CHECK(json["status"] == "no_trap");
    }
  }
  // The seed part: 2 and 4 are parallel, 1 and 3 can be fed.
  CHECK(trap_json({"--orientation", "1", part("seed000_example.json")})["preferred"] == 1);
  const auto two = trap_json({"--orientation", "2", part("seed000_example.json")}, 1);
  CHECK(two["reason"] == "parallel_stable_edges");
  CHECK(two["parallel_to"] == 4);
}

TEST_CASE("parallel stable edges: no guillotine trap, exit 1, with the reason", "[cli][trap]") {
  // Every edge of the 2 x 1 rectangle has a parallel twin.
  const auto json = trap_json({part("rectangle_2x1.json")}, 1);
  CHECK(json["status"] == "no_trap");
  CHECK(json["reason"] == "parallel_stable_edges");
  CHECK(json["trap"].is_null());
  CHECK(json["verified"] == false);
  CHECK(json["preferred"] == 2);  // the most probable (a long edge, 0.352)
  CHECK(json["parallel_to"] == 4);
  CHECK_THAT(json["message"].get<std::string>(), Catch::Matchers::Contains("parallel"));
  for (const auto& o : json["stable_orientations"]) {
    CHECK(o["safe_width"].is_null());
    CHECK(o["passes"].is_null());
  }
  CHECK(trap_json({"--orientation", "1", part("rectangle_2x1.json")}, 1)["parallel_to"] == 3);

  const auto r = run_command(GUILLOTINE_TRAP_BINARY, {part("rectangle_2x1.json")});
  CHECK(r.status == 1);
  CHECK_THAT(r.out, Catch::Matchers::Contains("no trap: "));
  CHECK_THAT(r.out, Catch::Matchers::Contains("parallel to that of orientation 4"));
  CHECK_THAT(r.out, Catch::Matchers::Contains("180 degrees"));
}

TEST_CASE("a part with a single stable orientation needs no trap", "[cli][trap]") {
  const auto json = trap_json({part("single_stable.json")}, 1);
  CHECK(json["status"] == "no_trap");
  CHECK(json["reason"] == "single_orientation");
  CHECK(json["preferred"] == 1);
  CHECK(json["stable_orientations"].size() == 1);
  CHECK(json["feed_rate"].get<double>() == 1.0);
  const auto r = run_command(GUILLOTINE_TRAP_BINARY, {part("single_stable.json")});
  CHECK(r.status == 1);
  CHECK_THAT(r.out, Catch::Matchers::Contains("single stable orientation"));
}

TEST_CASE("the physical rule's disagreement is marked and explained", "[cli][trap]") {
  // The L fed on orientation 2: orientation 3 (upright on its foot) falls
  // under the seed's support-segment rule, but the physical rule carries it.
  const auto json = trap_json({"--orientation", "2", part("l_shape.json")});
  check_designed(json);
  CHECK(json["physical_disagreements"] == nlohmann::json::array({3}));
  CHECK(orientation(json, 3)["passes"] == false);
  CHECK(orientation(json, 3)["physically_carried"] == true);
  CHECK(orientation(json, 1)["physically_carried"] == false);
  const auto r = run_command(GUILLOTINE_TRAP_BINARY, {"--orientation", "2", part("l_shape.json")});
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Matchers::Contains("falls *"));
  CHECK_THAT(r.out, Catch::Matchers::Contains(
                        "* rejected by the support-segment rule but would be carried across (physical rule)"));
  CHECK_THAT(r.out, Catch::Matchers::Contains("warning: under the physical rule"));
  // Without disagreements there is no footnote.
  const auto seed = run_command(GUILLOTINE_TRAP_BINARY, {part("seed000_example.json")});
  CHECK_THAT(seed.out, !Catch::Matchers::Contains("physical rule"));
}

TEST_CASE("several parts give one JSON line each, in input order, and exit 1 when one has no trap", "[cli][trap]") {
  const auto r = run_command(GUILLOTINE_TRAP_BINARY, {"--format", "json", part("triangle.json"), part("seed000_example.json"),
                                                      part("square.json"), part("l_shape.json")});
  INFO(r.err);
  CHECK(r.status == 1);
  std::istringstream lines(r.out);
  std::vector<std::string> names, statuses;
  for (std::string line; std::getline(lines, line);) {
    const auto json = nlohmann::json::parse(line);
    names.push_back(json["part"]);
    statuses.push_back(json["status"]);
  }
  CHECK(names == std::vector<std::string>{"triangle", "seed000_example", "square", "l_shape"});
  CHECK(statuses == std::vector<std::string>{"designed", "designed", "no_trap", "designed"});

  const auto all_designed =
      run_command(GUILLOTINE_TRAP_BINARY, {"--format", "json", part("triangle.json"), part("seed000_example.json")});
  CHECK(all_designed.status == 0);
  // Each part's line is the one it gets alone.
  CHECK(all_designed.out == run_command(GUILLOTINE_TRAP_BINARY, {"--format", "json", part("triangle.json")}).out +
                                run_command(GUILLOTINE_TRAP_BINARY, {"--format", "json", part("seed000_example.json")}).out);
  // Text: one block per part, separated by a blank line.
  const auto text = run_command(GUILLOTINE_TRAP_BINARY, {part("triangle.json"), part("seed000_example.json")});
  CHECK(text.status == 0);
  CHECK(text.out.find("part triangle:") < text.out.find("\n\npart seed000_example:"));
}

TEST_CASE("option --analyze still prints the part analysis", "[cli][trap]") {
  const auto trap = run_command(GUILLOTINE_TRAP_BINARY, {"--analyze", part("seed000_example.json")});
  const auto fence = run_command(FENCE_DESIGN_BINARY, {"--analyze", part("seed000_example.json")});
  CHECK(trap.status == 0);
  CHECK(trap.out == fence.out);
  CHECK_THAT(trap.out, Catch::Matchers::Contains("stable orientations"));
  // The options the analysis reads are taken with it.
  const auto json = run_command(GUILLOTINE_TRAP_BINARY, {"--analyze", "--format", "json", "--symmetry-tolerance", "0.1",
                                                         part("seed000_example.json")});
  CHECK(json.status == 0);
  CHECK(json.err.empty());
}

TEST_CASE("a design option with --analyze is an error, not ignored", "[cli][trap]") {
  // (A black-box review's: --analyze --orientation 7 printed the analysis and said nothing.)
  struct Case {
    const char* binary;
    std::vector<std::string> options;
    const char* named;
  };
  for (const Case& c : {Case{GUILLOTINE_TRAP_BINARY, {"--orientation", "7"}, "--orientation"},
                        Case{GUILLOTINE_TRAP_BINARY, {"--gap"}, "--gap"},
                        Case{GUILLOTINE_TRAP_BINARY, {"--min-trap-angle", "30"}, "--min-trap-angle"},
                        Case{FENCE_DESIGN_BINARY, {"--final-edge", "2"}, "--final-edge"},
                        Case{FENCE_DESIGN_BINARY, {"--check", "10,-20"}, "--check"}}) {
    std::vector<std::string> arguments = c.options;
    arguments.push_back("--analyze");
    arguments.push_back(part("seed000_example.json"));
    const auto r = run_command(c.binary, arguments);
    INFO(c.binary << " " << c.named);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Matchers::Contains(std::string(c.named) + " is a design option; --analyze"));
  }
}

TEST_CASE("option --svg draws the track, the cut and the part in every stable orientation", "[cli][trap][svg]") {
  Scratch_folder folder;
  const std::string svg_path = folder.file("seed.svg");
  const auto r = run_command(GUILLOTINE_TRAP_BINARY, {"--svg", svg_path, part("seed000_example.json")});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Matchers::Contains("verified by brute-force sweep"));  // still printed
  CHECK(folder.entries() == std::vector<std::string>{"seed.svg"});
  const std::string svg = partfeed::test::read_file(svg_path);
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK(tag_problem(svg).empty());
  CHECK_THAT(svg, Catch::Matchers::Contains("<title>guillotine trap for seed000_example"));
  CHECK(count(svg, "class=\"wall\"") == 1);
  CHECK(count(svg, "id=\"cut\"") == 1);
  CHECK(count(svg, "class=\"cut-line\"") == 2);
  CHECK(count(svg, "<polygon class=\"cut\"") == 1);
  CHECK(count(svg, "id=\"orientation-") == 4);
  CHECK(count(svg, "class=\"orientation passes\"") == 1);
  CHECK(count(svg, "class=\"orientation falls\"") == 3);
  CHECK(group(svg, "orientation-3").size() > 0);
  CHECK(svg.find("class=\"orientation passes\" id=\"orientation-3\"") != std::string::npos);
  // Each part rests on the wall: its lowest point is on y = 0 (SVG's y points down).
  for (int j = 1; j <= 4; ++j) {
    INFO("orientation " << j);
    const auto points = polygon_points(group(svg, "orientation-" + std::to_string(j)), "part");
    REQUIRE(points.size() == 5);  // the outline's 5 vertices
    double lowest = -1e300;
    for (const auto& p : points) lowest = std::max(lowest, p.second);
    CHECK(lowest == Approx(0.0).margin(1.0));
  }
  // The cut's two lines are g / sin(phi) apart along the wall (y = 0).
  const auto json = trap_json({part("seed000_example.json")});
  const auto band = polygon_points(svg.substr(svg.find("id=\"cut\"")), "cut");
  REQUIRE(band.size() == 4);
  CHECK(std::abs(band[1].first - band[0].first) ==
        Approx(json["trap"]["opening_length"].get<double>()).margin(2.0));
  // The plot of F_safe, with a marker per orientation and the line at g.
  CHECK(count(svg, "id=\"orientation-") == 4);
  const std::string plot = svg.substr(svg.find("<g class=\"safe-function\">"));
  CHECK(count(plot, "class=\"marker ") == 4);
  CHECK(count(plot, "class=\"trap-width\"") == 1);
  CHECK(count(plot, "class=\"safe\"") == 1);
}

TEST_CASE("option --svg: no file without a trap, one part file only, the path checked first", "[cli][trap][svg]") {
  Scratch_folder folder;
  const std::string svg_path = folder.file("x.svg");
  SECTION("no trap") {
    const auto r = run_command(GUILLOTINE_TRAP_BINARY, {"--svg", svg_path, part("rectangle_2x1.json")});
    CHECK(r.status == 1);
    CHECK_THAT(r.out, Catch::Matchers::Contains("no trap"));
  }
  SECTION("several parts") {
    const auto r = run_command(GUILLOTINE_TRAP_BINARY, {"--svg", svg_path, part("triangle.json"), part("seed000_example.json")});
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Matchers::Contains("--svg takes one part file"));
  }
  SECTION("with --analyze") {
    const auto r = run_command(GUILLOTINE_TRAP_BINARY, {"--svg", svg_path, "--analyze", part("seed000_example.json")});
    CHECK(r.status == 2);
    CHECK(r.out.empty());
  }
  SECTION("a missing folder") {
    const auto r = run_command(GUILLOTINE_TRAP_BINARY, {"--svg", "/nonexistent/dir/x.svg", part("seed000_example.json")});
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Matchers::Contains("/nonexistent/dir/x.svg"));
  }
  CHECK(folder.entries().empty());
}

TEST_CASE("a cut nearly along the track is reported and drawn only in part", "[cli][trap][svg]") {
  // The triangle's orientation 3 is fed best with phi at the open end of (0, 180).
  Scratch_folder folder;
  const std::string svg_path = folder.file("t.svg");
  const auto r = run_command(GUILLOTINE_TRAP_BINARY, {"--orientation", "3", "--svg", svg_path, part("triangle.json")});
  REQUIRE(r.status == 0);
  const auto json = trap_json({"--orientation", "3", part("triangle.json")});
  const double phi = json["trap"]["phi_deg"];
  if (std::sin(phi * pi / 180) < 0.1) {
    CHECK_THAT(r.out, Catch::Matchers::Contains("warning: the cut is within"));
    const std::string svg = partfeed::test::read_file(svg_path);
    CHECK(tag_problem(svg).empty());
    CHECK_THAT(svg, Catch::Matchers::Contains("runs on beyond this drawing"));
    CHECK(svg.size() < 200000);
  } else {
    CHECK_THAT(r.out, !Catch::Matchers::Contains("warning: the cut is within"));
  }
}

namespace {

std::string written(const Scratch_folder& folder, const std::string& name, const std::string& json) {
  const std::string path = folder.file(name);
  std::ofstream(path) << json;
  return path;
}

}  // namespace

TEST_CASE("a center of mass within rounding of an edge's line is refused, naming the edge", "[cli][trap]") {
  // (Fuzzing from the test data: a comb with C 1.3e-18 of its size inside its hull stopped with an internal
  // error, its brute-force check, whose outline is in doubles, rejecting every design.) A triangle with C
  // 10^-20 above its base: exit 2, the edge named, no output. 10^-9 above it: designed.
  const Scratch_folder folder;
  const auto triangle = [&](const char* name, const char* height) {
    return written(folder, name,
                   std::string(R"({"vertices":[["0","0"],["5/2","0"],["6/5","1"]],"center_of_mass":["7/10",")") +
                       height + "\"]}");
  };
  const auto refused = run_command(GUILLOTINE_TRAP_BINARY, {triangle("hair.json", "1e-20")});
  CHECK(refused.status == 2);
  CHECK(refused.out.empty());
  CHECK_THAT(refused.err, Catch::Matchers::Contains("hair.json: the center of mass lies"));
  CHECK_THAT(refused.err, Catch::Matchers::Contains("from the line of the convex hull's edge from (0, 0) to (5/2, 0)"));
  check_designed(trap_json({triangle("inside.json", "1e-9")}));
  // (Fuzzing: a gear with C 1.9e-18 of its size off a radial edge's line, the same internal error.) Any edge's
  // line: a notch's floor on y = 1, C 10^-20 above it, refused; C on it, designed.
  const auto notched = [&](const char* name, const char* y) {
    return written(folder, name,
                   std::string(R"({"vertices":[[0,0],[5,0],[4,4],[3,4],[3,1],[2,1],[2,4],[0,3]],"center_of_mass":["1",")") +
                       y + "\"]}");
  };
  const auto off_line = run_command(GUILLOTINE_TRAP_BINARY, {notched("notch_hair.json", "1.00000000000000000001")});
  CHECK(off_line.status == 2);
  CHECK_THAT(off_line.err, Catch::Matchers::Contains("from the line of edge 4-5 from (3, 1) to (2, 1)"));
  check_designed(trap_json({notched("notch_on_line.json", "1")}));
  // The same notched part 10^320 from the origin, beyond a double's range: its distances come from exact
  // differences, so it is designed, not refused.
  const auto far = [](int v) { return "\"1" + std::string(319, '0') + std::to_string(v) + "\""; };
  std::string outline;
  for (const auto& [x, y] : std::vector<std::pair<int, int>>{{0, 0}, {5, 0}, {4, 4}, {3, 4}, {3, 1}, {2, 1}, {2, 4}, {0, 3}})
    outline += (outline.empty() ? "[" : ",[") + far(x) + "," + far(y) + "]";
  check_designed(trap_json(
      {written(folder, "far.json", R"({"vertices":[)" + outline + R"(],"center_of_mass":[)" + far(1) + "," + far(1) + "]}")}));
}

TEST_CASE("a trap whose ranges are narrower than a machined cut holds is reported with a warning", "[cli][trap]") {
  // (A black-box review's: a near tie was returned with phi +-0.001 degrees and no word.) A quadrilateral
  // whose top and bottom edges are 1e-4 radians from parallel: its two long stable orientations' safe
  // widths all but tie at every cut.
  const Scratch_folder folder;
  const std::string quadrilateral =
      written(folder, "near_tie.json", R"({"vertices":[["0","0"],["10","0"],["10","4"],["0","4.001"]]})");
  const auto text = run_command(GUILLOTINE_TRAP_BINARY, {quadrilateral});
  CHECK(text.status == 0);
  CHECK_THAT(text.out, Catch::Matchers::Contains("warning: tight tolerances: the trap feeds only for phi within +-0.00098 "
                                                 "degrees and g within +-0.00011 (0.00098% of the part's diameter)"));
  // (Still designed: the JSON gives the ranges, as always.)
  const auto json = trap_json({quadrilateral});
  check_designed(json);
  CHECK(json["trap"]["phi_tolerance_deg"].get<double>() < 0.1);
  // With --gap, phi is fixed and only g is reported.
  CHECK_THAT(run_command(GUILLOTINE_TRAP_BINARY, {"--gap", quadrilateral}).out,
             Catch::Matchers::Contains("warning: tight tolerances: the trap feeds only for g within"));
  // A design with workable ranges has none.
  CHECK_THAT(run_command(GUILLOTINE_TRAP_BINARY, {part("seed000_example.json")}).out,
             !Catch::Matchers::Contains("tight tolerances"));
}

TEST_CASE("a black-box review's cases: shortfall, angles, tiny and huge parts, limits named by file", "[cli][trap]") {
  const Scratch_folder folder;
  // With no trap, the best cut and shortfall are the least short of every allowed cut's (an independent
  // model: -2.88 at phi = 87 degrees), not the first one tried (120 degrees, short by 10.48).
  const std::string heptagon = written(folder, "sf7_1.json",
                                       R"({"vertices":[["-89","42"],["-88","-44"],["7","-64"],["38","-70"],)"
                                       R"(["46","-22"],["49","1"],["43","74"]]})");
  const auto none = trap_json({"--min-trap-angle", "60", "--orientation", "3", heptagon}, 1);
  CHECK(none["best_shortfall"].get<double>() > -3.0);
  CHECK(std::fabs(none["best_phi_deg"].get<double>() - 87) < 1);
  // An orientation a hair short of 360 degrees reads 0, not 360.
  const std::string flat = written(folder, "flat.json", R"({"vertices":[[0,0],[1000000000,1],[500000000,900000000]]})");
  const auto flat_design = trap_json({flat});
  for (const auto& o : flat_design["stable_orientations"]) {
    CHECK(o["alpha_deg"].get<double>() < 360);
    CHECK(o["contact_normal_deg"].get<double>() < 360);
  }
  // A triangle 1e-50 across: widths to 10 significant digits, not 0; the text in exponent form. And
  // 1e148 across: the text's widths in exponent form (fixed point printed 63 wrong digits).
  const std::string tiny = written(folder, "tiny.json", R"({"vertices":[["0","0"],["1e-49","0"],["5e-50","9e-50"]]})");
  const auto small = trap_json({tiny});
  check_designed(small);
  CHECK(small["trap"]["width"].get<double>() == Approx(5.0478e-50).epsilon(1e-4));
  CHECK_THAT(run_command(GUILLOTINE_TRAP_BINARY, {tiny}).out, Catch::Matchers::Contains("width g = 5.048e-50"));
  const std::string huge = written(folder, "huge.json", R"({"vertices":[["0","0"],["1e149","0"],["5e148","9e148"]]})");
  CHECK_THAT(run_command(GUILLOTINE_TRAP_BINARY, {huge}).out, Catch::Matchers::Contains("width g = 5.047856277e+148"));
  // A tolerance shows its digits: g = 8682.78 +- 0.49, not 8683 +- 0.
  const std::string thin = written(folder, "thin.json", R"({"vertices":[[0,0],[100000,0],[50000,1]]})");
  CHECK_THAT(run_command(GUILLOTINE_TRAP_BINARY, {thin}).out, Catch::Matchers::Contains("(+-0.49)"));
  // With --min-trap-angle 0 a range that reaches 180 degrees is open there.
  const std::string pentagon =
      written(folder, "o1_8.json", R"({"vertices":[["83","8"],["47","5"],["33","19"],["-34","-65"],["29","-45"]]})");
  const auto open = trap_json({"--min-trap-angle", "0", "--orientation", "1", pentagon});
  check_designed(open);
  CHECK(open["trap"]["phi_range_deg"][1].get<double>() < 180);
  CHECK_THAT(run_command(GUILLOTINE_TRAP_BINARY, {"--min-trap-angle", "0", "--orientation", "1", pentagon}).out,
             Catch::Matchers::Contains(", 180) (+-"));
  // Its drawing too: 12 decimals drew a part 1e-11 across in a view box of 0 by 0.
  const std::string small_part = written(folder, "t12.json", R"({"vertices":[["0","0"],["1e-11","0"],["5e-12","9e-12"]]})");
  const std::string drawing = folder.file("t12.svg");
  REQUIRE(run_command(GUILLOTINE_TRAP_BINARY, {small_part, "--svg", drawing}).status == 0);
  std::stringstream svg;
  svg << std::ifstream(drawing).rdbuf();
  CHECK_THAT(svg.str(), !Catch::Matchers::Contains("viewBox=\"0 0 0 0\""));
  CHECK_THAT(svg.str(), Catch::Matchers::Contains("viewBox=\"-0.000000000006"));
  // A part beyond the design's limits is named, among several.
  const std::string needle = written(folder, "needle.json", R"({"vertices":[[0,0],[10000000,0],[5000000,1]]})");
  const auto r = run_command(GUILLOTINE_TRAP_BINARY, {"--format", "json", part("triangle.json"), needle});
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Matchers::Contains(needle + ": the part is"));
  // The message for no trap at all is one sentence per part of it.
  const auto equal = run_command(GUILLOTINE_TRAP_BINARY, {"--min-trap-angle", "89.999999999", part("triangle.json")});
  CHECK_THAT(equal.out, Catch::Matchers::Contains("no stable orientation can be fed; for the most probable, orientation"));
}
