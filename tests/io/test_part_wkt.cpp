// parse_part_wkt: POLYGON outer rings, exact coordinates, and messages that
// give the character offset and what was expected there.

#include <string>

#include <catch2/catch.hpp>

#include "partfeed/errors.h"
#include "partfeed/part_reader.h"

using Catch::Matchers::Contains;
using Catch::Matchers::Message;
using partfeed::Limit_exceeded;
using partfeed::Parse_error;
using partfeed::parse_part_wkt;
using partfeed::Part_description;
using partfeed::Part_limits;
using partfeed::Rational;
using partfeed::Rational_point;

namespace {

Part_description parse(const std::string& text, const Part_limits& limits = Part_limits()) {
  return parse_part_wkt(text, "part.wkt", limits);
}

}  // namespace

TEST_CASE("a closed WKT polygon loses its closing vertex", "[io][wkt]") {
  const Part_description part = parse_part_wkt("POLYGON((0 0, 4 0, 4 3, 0 0))", "parts/tri.wkt");
  REQUIRE(part.vertices.size() == 3);
  CHECK(part.vertices[0] == Rational_point{0, 0});
  CHECK(part.vertices[2] == Rational_point{4, 3});
  CHECK(part.name == "tri");
  CHECK(part.units == "mm");
  CHECK_FALSE(part.center_of_mass);
  CHECK(part.warnings.empty());
}

TEST_CASE("WKT keywords are case-insensitive and white space is free", "[io][wkt]") {
  const Part_description part = parse("\n  polygon ( (\t0 0 ,1 0,\n 0 1 ) ) \n");
  CHECK(part.vertices.size() == 3);  // an unclosed ring is accepted as is
  CHECK(parse("Polygon((0 0,1 0,0 1,0 0))").vertices.size() == 3);
}

TEST_CASE("WKT coordinates are exact", "[io][wkt]") {
  const Part_description part = parse("POLYGON((0.1 -2.5e-3, 1E3 .5, -0 7.))");
  REQUIRE(part.vertices.size() == 3);
  CHECK(part.vertices[0] == Rational_point{Rational(1, 10), Rational(-1, 400)});
  CHECK(part.vertices[1] == Rational_point{1000, Rational(1, 2)});
  CHECK(part.vertices[2] == Rational_point{0, 7});
}

TEST_CASE("WKT errors give the character offset and what was expected", "[io][wkt]") {
  CHECK_THROWS_MATCHES(parse("POLYGON((0 0, 1 0, 0 x))"), Parse_error,
                       Message("part.wkt: at character 22: invalid number \"x\": expected a digit at character 1, "
                               "found 'x'"));
  CHECK_THROWS_MATCHES(parse("POLYGON((0 0, 1))"), Parse_error,
                       Message("part.wkt: at character 16: expected white space and the y coordinate, found ')'"));
  CHECK_THROWS_MATCHES(parse("POLYGON((0 0 0, 1 0 0, 0 1 0))"), Parse_error,
                       Message("part.wkt: at character 14: expected ',' or ')' after a point (points are x y, without "
                               "z or m), found '0'"));
  CHECK_THROWS_MATCHES(parse("POLYGON(0 0, 1 0, 0 1)"), Parse_error,
                       Message("part.wkt: at character 9: expected '(' to open the outer ring, found '0'"));
  CHECK_THROWS_WITH(parse("POLYGON((0 0, 1 0, 0 1)"), Contains("at character 24: expected ')' to close the polygon, found the end of the text"));
  CHECK_THROWS_WITH(parse("POLYGON((0 0, 1 0, 0 1))x"), Contains("at character 25: expected the end of the text after the polygon, found 'x'"));
  CHECK_THROWS_WITH(parse("POLYGON((0 0, 1 0,))"), Contains("at character 19: expected the x coordinate of a point, found ')'"));
  CHECK_THROWS_WITH(parse("POLYGON(())"), Contains("at character 10: expected the x coordinate of a point, found ')'"));
  CHECK_THROWS_WITH(parse("POLYGON"), Contains("at character 8: expected '(' after POLYGON, found the end of the text"));
}

TEST_CASE("WKT other than a plain POLYGON is refused by name", "[io][wkt]") {
  CHECK_THROWS_MATCHES(parse("  MULTIPOLYGON(((0 0, 1 0, 0 1)))"), Parse_error,
                       Message("part.wkt: at character 3: expected POLYGON, found \"MULTIPOLYGON\""));
  CHECK_THROWS_WITH(parse("POLYGONS((0 0, 1 0, 0 1))"), Contains("expected POLYGON, found \"POLYGONS\""));
  CHECK_THROWS_WITH(parse("{\"vertices\": []}"), Contains("at character 1: expected POLYGON, found '{'"));
  CHECK_THROWS_WITH(parse("POLYGON EMPTY"), Contains("at character 9: POLYGON EMPTY has no outline"));
  CHECK_THROWS_WITH(parse("POLYGON Z ((0 0 1, 1 0 1, 0 1 1))"),
                    Contains("only two-dimensional polygons (x y) are supported, found \"Z\""));
}

TEST_CASE("WKT holes are refused", "[io][wkt]") {
  CHECK_THROWS_MATCHES(parse("POLYGON((0 0, 9 0, 9 9, 0 9, 0 0), (1 1, 2 1, 2 2, 1 1))"), Parse_error,
                       Message("part.wkt: at character 34: the polygon has inner rings (holes), which are not "
                               "supported; give the outer ring only"));
}

TEST_CASE("WKT numbers are decimals, not fractions", "[io][wkt]") {
  CHECK_THROWS_WITH(parse("POLYGON((0 0, 1/2 0, 0 1))"),
                    Contains("at character 15: fractions such as \"1/2\" are not WKT"));
}

TEST_CASE("WKT limits", "[io][wkt]") {
  Part_limits limits;
  limits.max_vertices = 3;
  // The closing repeat does not count against the limit.
  CHECK(parse("POLYGON((0 0, 1 0, 0 1, 0 0))", limits).vertices.size() == 3);
  CHECK_THROWS_MATCHES(parse("POLYGON((0 0, 1 0, 1 1, 0 1, 0 0))", limits), Limit_exceeded,
                       Message("part.wkt: more than 3 vertices (the limit is max_vertices)"));
  CHECK_THROWS_AS(parse("POLYGON((0 0, 1 0, 1 1, 0 1, 5 5, 0 0", limits), Limit_exceeded);
  CHECK_THROWS_MATCHES(parse("POLYGON((0 0, 1e999999 0, 0 1))"), Limit_exceeded,
                       Message("part.wkt: at character 15: number \"1e999999\" has an exponent beyond -100000 .. 100000"));
}

TEST_CASE("WKT encoding and empty input", "[io][wkt]") {
  CHECK_THROWS_WITH(parse("\xEF\xBB\xBFPOLYGON((0 0, 1 0, 0 1))"), Contains("starts with a UTF-8 byte-order mark"));
  CHECK_THROWS_MATCHES(parse("  \n"), Parse_error, Message("part.wkt: is empty"));
  CHECK_THROWS_WITH(parse("POLYGON((0 0, 1 0, 0 \x01))"), Contains("invalid number \"\\x01\""));
}
