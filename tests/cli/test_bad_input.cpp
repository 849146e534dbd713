// Every file in tests/data/bad goes through both tools (designing and
// analysing): exit status 2 and one line on stderr that names the problem.

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>

#include "run_command.h"

using partfeed::test::run_command;

namespace {

struct Bad_case {
  const char* file;
  const char* message;  // what the one-line error must name
};

const Bad_case bad_cases[] = {
    {"bowtie.json", "edge 0-1 and edge 2-3 intersect"},
    {"two_distinct_vertices.json", "2 distinct vertices"},
    {"all_collinear.json", "collinear"},
    {"zero_area_spike.json", "doubles back"},
    {"vertex_on_edge.json", "vertex 4 (2, 0) lies on edge 0-1"},
    {"vertex_repeated_out_of_sequence.json", "vertex 5 repeats vertex 2"},
    {"com_outside_hull.json", "outside the convex hull"},
    {"com_on_hull_boundary.json", "boundary of the convex hull"},
    {"com_on_vertex.json", "exactly on vertex 2"},
    {"empty.json", "empty"},
    {"not_json.json", "not_json.json"},
    {"truncated.json", "truncated.json"},
    {"byte_order_mark.json", "byte-order mark"},
    {"not_utf8.json", "UTF-8"},
    {"vertices_not_a_list.json", "vertices"},
    {"pair_of_three_numbers.json", "vertices[0]"},
    {"string_not_a_number.json", "vertices[1][0]"},
    {"nan.json", "nan.json"},
    {"infinity.json", "infinity.json"},
    {"huge_exponent.json", "vertices[1][0]"},
    {"thousands_of_digits.json", "vertices[1][0]"},
    {"duplicate_key.json", "duplicate"},
    {"top_level_not_object.json", "object"},
    {"wkt_bowtie.wkt", "crosses itself"},
    {"wkt_malformed.wkt", "wkt_malformed.wkt"},
};

std::string bad(const char* file) { return std::string(PARTFEED_TEST_DATA_DIR) + "/bad/" + file; }

void check_rejected(const partfeed::test::Command_result& r, const std::string& message) {
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::Matchers::Contains(message));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}

}  // namespace

TEST_CASE("every bad part file is rejected by both tools with a message naming the problem", "[cli][bad]") {
  for (const Bad_case& c : bad_cases) {
    INFO("file: " << c.file);
    check_rejected(run_command(FENCE_DESIGN_BINARY, {bad(c.file)}), c.message);
    check_rejected(run_command(FENCE_DESIGN_BINARY, {"--analyze", bad(c.file)}), c.message);
    check_rejected(run_command(GUILLOTINE_TRAP_BINARY, {"--analyze", bad(c.file)}), c.message);
    check_rejected(run_command(GUILLOTINE_TRAP_BINARY, {bad(c.file)}), c.message);
  }
}

TEST_CASE("every file in tests/data/bad has a case", "[cli][bad]") {
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(PARTFEED_TEST_DATA_DIR) + "/bad")) {
    ++files;
    const std::string name = entry.path().filename().string();
    INFO(name);
    CHECK(std::any_of(std::begin(bad_cases), std::end(bad_cases), [&](const Bad_case& c) { return name == c.file; }));
  }
  CHECK(files == std::size(bad_cases));
}

TEST_CASE("missing files and directories are rejected", "[cli][bad]") {
  check_rejected(run_command(FENCE_DESIGN_BINARY, {"/nonexistent/part.json"}), "/nonexistent/part.json");
  check_rejected(run_command(FENCE_DESIGN_BINARY, {PARTFEED_TEST_DATA_DIR}), "directory");
  check_rejected(run_command(GUILLOTINE_TRAP_BINARY, {"/nonexistent/part.json"}), "/nonexistent/part.json");
  check_rejected(run_command(GUILLOTINE_TRAP_BINARY, {PARTFEED_TEST_DATA_DIR}), "directory");
  // A bad file after a good one: nothing is printed for the good one either.
  check_rejected(run_command(GUILLOTINE_TRAP_BINARY, {std::string(PARTFEED_DATA_DIR) + "/parts/triangle.json", bad("bowtie.json")}),
                 "edge 0-1 and edge 2-3 intersect");
}

TEST_CASE("bad options are rejected with status 2", "[cli][bad]") {
  const std::string part = std::string(PARTFEED_DATA_DIR) + "/parts/seed000_example.json";
  const std::vector<std::vector<std::string>> bad_options = {
      {"--no-such-flag"},
      {"--min-fence-angle", "95"},
      {"--fence-friction", "-1"},
      {"--final-edge", "0"},
      {"--final-edge", "5"},  // the part has 4 stable orientations
      {"--trials", "0", "--noise-deg", "1"},
      {"--noise-deg", "1"},  // needs --trials
      {"--noise-deg", "1e308", "--trials", "3"},  // beyond any angle: the perturbed angles would overflow
      {"--min-fence-angle", "60", "--max-fence-angle", "30"},
      {"--format", "xml"},
      {"--fence-friction", "abc"},
  };
  for (const auto& options : bad_options) {
    std::vector<std::string> arguments = options;
    arguments.push_back(part);
    INFO(arguments.front() << " " << (arguments.size() > 2 ? arguments[1] : ""));
    const auto r = run_command(FENCE_DESIGN_BINARY, arguments);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  CHECK(run_command(FENCE_DESIGN_BINARY, {}).status == 2);
  CHECK(run_command(GUILLOTINE_TRAP_BINARY, {"--bogus", part}).status == 2);
}

TEST_CASE("bad trap options are rejected with status 2 and a message naming the option", "[cli][bad]") {
  const std::string part = std::string(PARTFEED_DATA_DIR) + "/parts/seed000_example.json";
  struct Bad_option {
    std::vector<std::string> options;
    const char* message;
  };
  const std::vector<Bad_option> bad_options = {
      {{"--orientation", "0"}, "--orientation"},  // 1-based: 0 is no orientation
      {{"--orientation", "-1"}, "--orientation"},
      {{"--orientation", "5"}, "--orientation 5"},  // the part has 4 stable orientations
      {{"--orientation", "1.5"}, "--orientation"},
      {{"--orientation", "two"}, "--orientation"},
      {{"--min-trap-angle", "95"}, "--min-trap-angle"},
      {{"--min-trap-angle", "90"}, "--min-trap-angle"},  // [0, 90): 90 leaves no angle
      {{"--min-trap-angle", "-1"}, "--min-trap-angle"},
      {{"--min-trap-angle", "nan"}, "--min-trap-angle"},
      {{"--min-trap-angle", "inf"}, "--min-trap-angle"},
      {{"--min-trap-angle", "abc"}, "--min-trap-angle"},
      {{"--symmetry-tolerance", "5"}, "--symmetry-tolerance"},
      {{"--format", "xml"}, "--format"},
      {{"--bogus"}, "--bogus"},
  };
  for (const auto& c : bad_options) {
    std::vector<std::string> arguments = c.options;
    arguments.push_back(part);
    INFO(arguments.front() << " " << (arguments.size() > 2 ? arguments[1] : ""));
    check_rejected(run_command(GUILLOTINE_TRAP_BINARY, arguments), c.message);
  }
  // Checked for every part before any design is printed.
  const std::string triangle = std::string(PARTFEED_DATA_DIR) + "/parts/triangle.json";
  check_rejected(run_command(GUILLOTINE_TRAP_BINARY, {"--orientation", "4", part, triangle}), "--orientation 4");
  CHECK(run_command(GUILLOTINE_TRAP_BINARY, {}).status == 2);
  CHECK(run_command(GUILLOTINE_TRAP_BINARY, {"--orientation", "4", part}).status == 1);  // valid, parallel to 2
}
