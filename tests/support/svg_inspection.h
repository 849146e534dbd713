#pragma once
// Looking into SVG text in tests without an XML parser: the drawings are
// written by partfeed's own Svg_writer, one element a line, attributes in a
// fixed order, so plain text search finds what a test needs.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace partfeed::test {

// How often `what` occurs in `text`, counting occurrences that do not overlap.
std::size_t count(const std::string& text, const std::string& what);

// Tags nest and close; returns what went wrong, or "" when all is well.
std::string tag_problem(const std::string& xml);

// The SVG text of the group with this id, up to its first </g> ("" when
// there is no such group). Precondition: the group holds no nested groups.
std::string group(const std::string& svg, const std::string& id);

// The points of the first polygon with this class inside `text`, in the
// SVG frame (y down); none when there is no such polygon.
std::vector<std::pair<double, double>> polygon_points(const std::string& text, const std::string& css_class);

// The values of `attribute` in every element that carries `marker`.
std::vector<std::string> attribute_of(const std::string& xml, const std::string& marker, const std::string& attribute);

}  // namespace partfeed::test
