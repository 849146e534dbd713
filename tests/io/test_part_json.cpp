// parse_part_json: the schema, exact coordinates from JSON numbers and
// strings, and messages that name the file and the JSON path.

#include <algorithm>
#include <clocale>
#include <string>

#include <catch2/catch.hpp>

#include "partfeed/errors.h"
#include "partfeed/part_reader.h"

using Catch::Matchers::Contains;
using Catch::Matchers::Message;
using partfeed::Limit_exceeded;
using partfeed::Parse_error;
using partfeed::parse_part_json;
using partfeed::Part_description;
using partfeed::Part_limits;
using partfeed::Rational;
using partfeed::Rational_point;

namespace {

Part_description parse(const std::string& text, const Part_limits& limits = Part_limits()) {
  return parse_part_json(text, "part.json", limits);
}

// A valid document with `vertex` as the second vertex of a triangle.
std::string with_second_vertex(const std::string& vertex) {
  return R"({"vertices": [[0, 0], )" + vertex + R"(, [0, 3]]})";
}

Rational power_of_ten(unsigned long exponent) {
  mpz_class power;
  mpz_ui_pow_ui(power.get_mpz_t(), 10, exponent);
  return Rational(power);
}

}  // namespace

TEST_CASE("every key of a part file is read", "[io][json]") {
  const Part_description part = parse(R"({
    "name": "bracket",
    "units": "in",
    "vertices": [[0, 0], [4, 0], [4, 3], [0, 3]],
    "center_of_mass": [1, "3/2"]
  })");
  CHECK(part.name == "bracket");
  CHECK(part.units == "in");
  REQUIRE(part.vertices.size() == 4);
  CHECK(part.vertices[2] == Rational_point{4, 3});
  REQUIRE(part.center_of_mass);
  CHECK(*part.center_of_mass == Rational_point{1, Rational(3, 2)});
  CHECK(part.warnings.empty());
}

TEST_CASE("optional keys have defaults", "[io][json]") {
  const Part_description part = parse_part_json(R"({"vertices": [[0, 0], [1, 0], [0, 1]]})", "parts/wedge.v2.json");
  CHECK(part.name == "wedge.v2");
  CHECK(part.units == "mm");
  CHECK_FALSE(part.center_of_mass);
  CHECK(parse(R"({"vertices": []})").vertices.empty());
}

TEST_CASE("JSON numbers are read exactly from their text", "[io][json]") {
  const auto second = [](const std::string& vertex) { return parse(with_second_vertex(vertex)).vertices[1]; };
  CHECK(second("[0.1, 0.2]") == Rational_point{Rational(1, 10), Rational(1, 5)});
  CHECK(second("[1e-30, 1E30]") == Rational_point{1 / power_of_ten(30), power_of_ten(30)});
  CHECK(second("[-2.5e+3, 12.50]") == Rational_point{-2500, Rational(25, 2)});
  // Below the smallest double: nlohmann's double is 0, the text is not.
  CHECK(second("[1e-400, 1]").x == 1 / power_of_ten(400));
  // Beyond 64 bits, nlohmann hands integers over as doubles with their text.
  CHECK(second("[123456789012345678901234567890, -9223372036854775808]") ==
        Rational_point{Rational(mpz_class("123456789012345678901234567890")), Rational(mpz_class("-9223372036854775808"))});
  CHECK(second("[18446744073709551615, -0]") == Rational_point{Rational(mpz_class("18446744073709551615")), 0});
}

TEST_CASE("coordinates may be numeric strings", "[io][json]") {
  const auto second = [](const std::string& vertex) { return parse(with_second_vertex(vertex)).vertices[1]; };
  CHECK(second(R"(["0.1", "3/8"])") == Rational_point{Rational(1, 10), Rational(3, 8)});
  CHECK(second(R"(["-7/2", "1e-30"])") == Rational_point{Rational(-7, 2), 1 / power_of_ten(30)});
  CHECK(second(R"(["1e400", 4])").x == power_of_ten(400));
}

TEST_CASE("a decimal point other than '.' in the C locale does not change numbers", "[io][json]") {
  // nlohmann copies the locale's decimal point into a number's text.
  const std::string previous = std::setlocale(LC_NUMERIC, nullptr);
  bool switched = false;
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8", "nl_NL.UTF-8"})
    if (std::setlocale(LC_NUMERIC, name) != nullptr) {
      switched = true;
      break;
    }
  if (!switched) {
    WARN("no locale with a decimal comma is installed; not tested");
    return;
  }
  Rational x;
  try {
    x = parse(with_second_vertex("[0.1, 2]")).vertices[1].x;
  } catch (...) {
    std::setlocale(LC_NUMERIC, previous.c_str());
    throw;
  }
  std::setlocale(LC_NUMERIC, previous.c_str());
  CHECK(x == Rational(1, 10));
}

TEST_CASE("schema errors name the file and the JSON path", "[io][json]") {
  CHECK_THROWS_MATCHES(parse(R"({"vertices": [[0, 0], [1, 0], [1, 1], [0, true]]})"), Parse_error,
                       Message("part.json: vertices[3][1]: expected a number or a numeric string, got true"));
  CHECK_THROWS_MATCHES(parse(R"({"vertices": [[0, 0], [1, 0], [1, 1, 2]]})"), Parse_error,
                       Message("part.json: vertices[2]: expected a pair [x, y], got 3 values"));
  CHECK_THROWS_WITH(parse(R"({"vertices": [[0, 0], [1]]})"), Contains("vertices[1]: expected a pair [x, y], got 1 value"));
  CHECK_THROWS_WITH(parse(R"({"vertices": [[0, 0], 7]})"), Contains("vertices[1]: expected a pair [x, y], got 7"));
  CHECK_THROWS_WITH(parse(R"({"vertices": [{"x": 0, "y": 0}]})"),
                    Contains("vertices[0]: expected a pair [x, y], got an object"));
  CHECK_THROWS_MATCHES(parse(R"({"vertices": {"a": [0, 0]}})"), Parse_error,
                       Message("part.json: vertices: expected a list of [x, y] pairs, got an object"));
  CHECK_THROWS_WITH(parse(R"({"vertices": "0 0, 1 0"})"),
                    Contains("vertices: expected a list of [x, y] pairs, got \"0 0, 1 0\""));
  CHECK_THROWS_WITH(parse(R"({"vertices": [[0, null]]})"), Contains("vertices[0][1]: expected a number or a numeric string, got null"));
  CHECK_THROWS_WITH(parse(R"({"vertices": [[[0], 1]]})"), Contains("vertices[0][0]: expected a number or a numeric string, got a list"));
  CHECK_THROWS_WITH(parse(R"({"vertices": [], "center_of_mass": [1]})"),
                    Contains("center_of_mass: expected a pair [x, y], got 1 value"));
  CHECK_THROWS_WITH(parse(R"({"vertices": [], "center_of_mass": null})"),
                    Contains("center_of_mass: expected a pair [x, y], got null"));
  CHECK_THROWS_MATCHES(parse(R"({"vertices": [], "name": 5})"), Parse_error,
                       Message("part.json: name: expected a string, got 5"));
  CHECK_THROWS_WITH(parse(R"({"vertices": [], "units": ["mm"]})"), Contains("units: expected a string, got a list"));
  CHECK_THROWS_MATCHES(parse(R"({"name": "no outline"})"), Parse_error, Message("part.json: missing key \"vertices\""));
}

TEST_CASE("bad numeric strings are refused with their path", "[io][json]") {
  CHECK_THROWS_MATCHES(parse(with_second_vertex(R"(["abc", 0])")), Parse_error,
                       Message("part.json: vertices[1][0]: invalid number \"abc\": expected a digit at character 1, "
                               "found 'a'"));
  CHECK_THROWS_WITH(parse(with_second_vertex(R"([0, "1/0"])")), Contains("vertices[1][1]: invalid number \"1/0\": the denominator is zero"));
  CHECK_THROWS_WITH(parse(with_second_vertex(R"([0, " 1"])")), Contains("white space is not allowed"));
  CHECK_THROWS_WITH(parse(with_second_vertex(R"([0, "NaN"])")), Contains("NaN and infinity"));
  CHECK_THROWS_WITH(parse(with_second_vertex(R"([0, ""])")), Contains("the text is empty"));
}

TEST_CASE("numbers beyond a double's range must be strings", "[io][json]") {
  CHECK_THROWS_MATCHES(parse(with_second_vertex("[1e400, 0]")), Parse_error,
                       Message("part.json: vertices[1][0]: the number 1e400 is beyond the range of JSON numbers this "
                               "reader accepts (about 1.8e308); write it as a string, \"1e400\""));
  CHECK_THROWS_WITH(parse(R"({"vertices": [], "center_of_mass": [0, -1)" + std::string(400, '0') + "]}"),
                    Contains("center_of_mass[1]: the number -1000"));
}

TEST_CASE("coordinate size limits apply to numbers and strings", "[io][json]") {
  Part_limits limits;
  limits.max_coordinate_bits = 64;
  CHECK_THROWS_MATCHES(parse(with_second_vertex("[0, 1e30]"), limits), Limit_exceeded,
                       Message("part.json: vertices[1][1]: number \"1e30\" needs at least 101 bits (numerator plus "
                               "denominator), more than the limit of 64"));
  CHECK_THROWS_AS(parse(with_second_vertex(R"(["1/123456789012345678901", 0])"), limits), Limit_exceeded);
  CHECK_THROWS_WITH(parse(R"({"vertices": [], "center_of_mass": [0, "1e-2000"]})"),
                    Contains("center_of_mass[1]: number \"1e-2000\" needs at least"));
}

TEST_CASE("the vertex limit is enforced while parsing", "[io][json]") {
  Part_limits limits;
  limits.max_vertices = 3;
  CHECK(parse(R"({"vertices": [[0, 0], [1, 0], [0, 1]]})", limits).vertices.size() == 3);
  CHECK_THROWS_MATCHES(parse(R"({"vertices": [[0, 0], [1, 0], [0, 1], [1, 1]]})", limits), Limit_exceeded,
                       Message("part.json: vertices: more than 3 vertices (the limit is max_vertices)"));
  // Refused at the fourth vertex, before the syntax error further on is seen.
  CHECK_THROWS_AS(parse(R"({"vertices": [[0, 0], [1, 0], [0, 1], [1, 1], oops)", limits), Limit_exceeded);
}

TEST_CASE("duplicate keys are errors at every level", "[io][json]") {
  CHECK_THROWS_MATCHES(parse(R"({"name": "a", "vertices": [], "name": "b"})"), Parse_error,
                       Message("part.json: duplicate key \"name\""));
  CHECK_THROWS_MATCHES(parse(R"({"vertices": [], "vertices": []})"), Parse_error,
                       Message("part.json: duplicate key \"vertices\""));
  CHECK_THROWS_MATCHES(parse(R"({"vertices": [], "meta": {"author": "x", "author": "y"}})"), Parse_error,
                       Message("part.json: meta: duplicate key \"author\""));
  CHECK_THROWS_MATCHES(parse(R"({"vertices": [], "meta": [0, {"a b": {"c": 1, "c": 2}}]})"), Parse_error,
                       Message("part.json: meta[1][\"a b\"]: duplicate key \"c\""));
}

TEST_CASE("unknown top-level keys give a warning, not an error", "[io][json]") {
  const Part_description part =
      parse(R"({"vertices": [[0, 0], [1, 0], [0, 1]], "foo": {"deep": [1, 2, {"x": null}]}, "material": "steel"})");
  REQUIRE(part.warnings.size() == 2);
  CHECK(part.warnings[0] == "part.json: unknown key \"foo\" ignored");
  CHECK_THAT(part.warnings[1], Contains("unknown key \"material\" ignored"));
  CHECK(part.vertices.size() == 3);
  // A long key is cut short in the warning, between characters.
  std::string long_key;
  for (int i = 0; i < 30; ++i) long_key += "\xC3\xA9";  // "é"
  const std::string warning = parse(R"({"vertices": [], ")" + long_key + R"(": 1})").warnings.at(0);
  CHECK_THAT(warning, Contains("...\" (60 bytes) ignored"));
  CHECK(std::count(warning.begin(), warning.end(), '\xC3') == std::count(warning.begin(), warning.end(), '\xA9'));
  // Only the top level has a schema; nested objects of unknown keys are free.
  CHECK(parse(R"({"vertices": [], "meta": {"vertices": 3}})").warnings.size() == 1);
}

TEST_CASE("the top level must be an object", "[io][json]") {
  CHECK_THROWS_MATCHES(parse("[[0, 0], [1, 0], [0, 1]]"), Parse_error,
                       Message("part.json: expected a JSON object at the top level, got a list"));
  CHECK_THROWS_WITH(parse("42"), Contains("expected a JSON object at the top level, got 42"));
  CHECK_THROWS_WITH(parse(R"("vertices")"), Contains("got \"vertices\""));
}

TEST_CASE("JSON syntax errors give the byte position", "[io][json]") {
  CHECK_THROWS_MATCHES(parse("{\"vertices\": [[0, 0],\n [1, 0] [0, 1]]}"), Parse_error,
                       Message("part.json: invalid JSON at byte 31 (line 2, column 9): syntax error while parsing "
                               "array - unexpected '['; expected ']'"));
  CHECK_THROWS_WITH(parse(R"({"vertices": [[0, 0]])"), Contains("part.json: invalid JSON at byte 22 (line 1, column 22)") &&
                                                            Contains("unexpected end of input"));
  CHECK_THROWS_WITH(parse(R"({"vertices": []} {})"), Contains("expected end of input"));
  CHECK_THROWS_WITH(parse(R"({"vertices": [[0, 0,]]})"), Contains("invalid JSON at byte"));
  CHECK_THROWS_WITH(parse(R"({'vertices': []})"), Contains("invalid JSON at byte 2 (line 1, column 2)"));
  CHECK_THROWS_WITH(parse("{\"vertices\": [], // comment\n}"), Contains("invalid JSON"));
}

TEST_CASE("encoding problems are named", "[io][json]") {
  CHECK_THROWS_MATCHES(parse("\xEF\xBB\xBF{\"vertices\": []}"), Parse_error,
                       Message("part.json: starts with a UTF-8 byte-order mark; save the file without it"));
  CHECK_THROWS_WITH(parse(std::string("\xFF\xFE{\0\"\0", 6)), Contains("UTF-16"));
  CHECK_THROWS_WITH(parse("{\"vertices\": [], \"name\": \"caf\xE9\"}"),
                    Contains("invalid JSON at byte") && Contains("ill-formed UTF-8") && Contains("\\xe9"));
  CHECK(parse("{\"vertices\": [], \"name\": \"caf\xC3\xA9\"}").name == "caf\xC3\xA9");
}

TEST_CASE("empty input is named as such", "[io][json]") {
  CHECK_THROWS_MATCHES(parse(""), Parse_error, Message("part.json: is empty"));
  CHECK_THROWS_MATCHES(parse(" \n\t\r\n"), Parse_error, Message("part.json: is empty"));
}

TEST_CASE("absurd nesting is refused", "[io][json]") {
  const std::string deep = R"({"vertices": [], "x": )" + std::string(1000, '[') + std::string(1000, ']') + "}";
  CHECK_THROWS_AS(parse(deep), Limit_exceeded);
  CHECK_THROWS_MATCHES(parse(deep), Limit_exceeded, Message("part.json: x: nested deeper than 256 levels"));
}
