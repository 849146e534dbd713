// read_part_description and load_part: files on disk, format detection, and
// messages that name the file.

#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "partfeed/errors.h"
#include "partfeed/part.h"
#include "partfeed/part_reader.h"

using Catch::Matchers::Contains;
using Catch::Matchers::Message;
using Catch::Matchers::StartsWith;
using partfeed::Invalid_part;
using partfeed::load_part;
using partfeed::Parse_error;
using partfeed::Part;
using partfeed::Part_description;
using partfeed::Rational;
using partfeed::Rational_point;
using partfeed::read_part_description;

namespace {

std::string data(const std::string& name) { return std::string(PARTFEED_TEST_DATA_DIR) + "/io/" + name; }

}  // namespace

TEST_CASE("a JSON part file is read", "[io][file]") {
  const Part_description part = read_part_description(data("bracket.json"));
  CHECK(part.name == "bracket");
  CHECK(part.vertices.size() == 6);
  REQUIRE(part.center_of_mass);
  CHECK(*part.center_of_mass == Rational_point{Rational(25, 2), Rational(21, 2)});
}

TEST_CASE("a JSON part without a name is named after its file", "[io][file]") {
  const Part_description part = read_part_description(data("unnamed_triangle.json"));
  CHECK(part.name == "unnamed_triangle");
  CHECK(part.vertices[1].x == Rational(1, 10));
  REQUIRE(part.warnings.size() == 1);
  CHECK(part.warnings[0] == data("unnamed_triangle.json") + ": unknown key \"revision\" ignored");
}

TEST_CASE("load_part passes the file's warnings on as the reader words them", "[io][file]") {
  std::vector<std::string> warnings;
  partfeed::load_part(data("unnamed_triangle.json"), partfeed::Part_limits(), &warnings);
  REQUIRE(warnings.size() == 1);
  // The path once: the reader already starts its warnings with it.
  CHECK(warnings[0] == data("unnamed_triangle.json") + ": unknown key \"revision\" ignored");
}

TEST_CASE("WKT is recognised by its first word", "[io][file]") {
  const Part_description square = read_part_description(data("square.wkt"));
  CHECK(square.name == "square");
  CHECK(square.vertices.size() == 4);
  CHECK(read_part_description(data("lowercase_after_blank_lines.wkt")).vertices.size() == 4);
  CHECK_THROWS_WITH(read_part_description(data("with_hole.wkt")),
                    StartsWith(data("with_hole.wkt") + ": at character 34:") && Contains("holes"));
}

TEST_CASE("file errors name the file", "[io][file]") {
  const std::string missing = data("no_such_part.json");
  CHECK_THROWS_MATCHES(read_part_description(missing), Parse_error,
                       Message("cannot open " + missing + ": No such file or directory"));
  CHECK_THROWS_MATCHES(read_part_description(data("")), Parse_error, Message(data("") + " is a directory"));
  CHECK_THROWS_MATCHES(read_part_description(PARTFEED_TEST_DATA_DIR), Parse_error,
                       Message(std::string(PARTFEED_TEST_DATA_DIR) + " is a directory"));
  CHECK_THROWS_MATCHES(read_part_description(data("empty.json")), Parse_error, Message(data("empty.json") + ": is empty"));
  CHECK_THROWS_MATCHES(read_part_description(data("byte_order_mark.json")), Parse_error,
                       Message(data("byte_order_mark.json") +
                               ": starts with a UTF-8 byte-order mark; save the file without it"));
  CHECK_THROWS_WITH(read_part_description(data("missing_comma.json")),
                    StartsWith(data("missing_comma.json") + ": invalid JSON at byte") && Contains("(line 2, column"));
}

TEST_CASE("load_part builds the part", "[io][file]") {
  const Part part = load_part(data("bracket.json"));
  CHECK(part.name() == "bracket");
  CHECK(part.center_of_mass_given());
  CHECK(part.center_of_mass() == Rational_point{Rational(25, 2), Rational(21, 2)});
  CHECK(part.vertices().size() == 6);
  CHECK(load_part(data("square.wkt")).name() == "square");
  CHECK(load_part(data("unnamed_triangle.json")).name() == "unnamed_triangle");
}

TEST_CASE("load_part names the file when the geometry is wrong", "[io][file]") {
  CHECK_THROWS_AS(load_part(data("bowtie.json")), Invalid_part);
  CHECK_THROWS_WITH(load_part(data("bowtie.json")), StartsWith(data("bowtie.json") + ": ") && Contains("crosses"));
  CHECK_THROWS_AS(load_part(data("center_of_mass_outside.json")), Invalid_part);
  CHECK_THROWS_WITH(load_part(data("center_of_mass_outside.json")),
                    StartsWith(data("center_of_mass_outside.json") + ": ") && Contains("outside the convex hull"));
}

TEST_CASE("every example part in data/parts loads without warnings", "[io][file]") {
  std::size_t count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(PARTFEED_DATA_DIR "/parts")) {
    if (entry.path().extension() != ".json") continue;
    const std::string path = entry.path().string();
    INFO(path);
    const Part_description description = read_part_description(path);
    CHECK(description.warnings.empty());
    CHECK_NOTHROW(load_part(path));
    ++count;
  }
  CHECK(count > 0);
}
