#include "part_state.h"

#include <string>

#include "partfeed/errors.h"
#include "partfeed/part_reader.h"

namespace partfeed::python {

namespace {

// Push_function refuses a bad tolerance too, but without naming the keyword.
double checked_symmetry_tolerance(double degrees) {
  if (!(degrees >= 0 && degrees < 1))
    throw Invalid_option("symmetry_tolerance_degrees must lie in [0, 1) degrees, not " + std::to_string(degrees));
  return degrees;
}

// The part a file or text describes, keeping what Part does not: its units
// and warnings (which already start with the source name).
std::shared_ptr<Part_state> state_from_description(Part_description description, const std::string& source,
                                                   double symmetry_tolerance_degrees) {
  checked_symmetry_tolerance(symmetry_tolerance_degrees);
  std::string units = std::move(description.units);
  std::vector<std::string> warnings = std::move(description.warnings);
  Part part = part_from_description(std::move(description), source);
  return std::make_shared<Part_state>(std::move(part), std::move(units), std::move(warnings),
                                      symmetry_tolerance_degrees);
}

Rational coordinate(const std::string& text, const std::string& where) {
  try {
    return parse_rational(text);
  } catch (const Parse_error& e) {
    throw Parse_error(where + ": " + e.what());
  } catch (const Limit_exceeded& e) {
    throw Limit_exceeded(where + ": " + e.what());
  }
}

Rational_point point(const Text_point& text, const std::string& where) {
  return {coordinate(text.first, where + "[0]"), coordinate(text.second, where + "[1]")};
}

}  // namespace

Part_state::Part_state(Part part_, std::string units_, std::vector<std::string> warnings_,
                       double symmetry_tolerance_degrees)
    : part(std::move(part_)),
      units(std::move(units_)),
      warnings(std::move(warnings_)),
      push(part, checked_symmetry_tolerance(symmetry_tolerance_degrees)) {}

std::shared_ptr<Part_state> part_from_file(const std::string& path, double symmetry_tolerance_degrees) {
  return state_from_description(read_part_description(path), path, symmetry_tolerance_degrees);
}

std::shared_ptr<Part_state> part_from_text(const std::string& text, const std::string& source,
                                           double symmetry_tolerance_degrees) {
  return state_from_description(parse_part_text(text, source), source, symmetry_tolerance_degrees);
}

std::shared_ptr<Part_state> part_from_outline(const std::vector<Text_point>& vertices,
                                              const std::optional<Text_point>& center_of_mass, const std::string& name,
                                              double symmetry_tolerance_degrees) {
  checked_symmetry_tolerance(symmetry_tolerance_degrees);
  std::vector<Rational_point> outline;
  outline.reserve(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) outline.push_back(point(vertices[i], "vertices[" + std::to_string(i) + "]"));
  std::optional<Rational_point> center;
  if (center_of_mass) center = point(*center_of_mass, "center_of_mass");
  return std::make_shared<Part_state>(Part(std::move(outline), std::move(center), name), "mm",
                                      std::vector<std::string>(), symmetry_tolerance_degrees);
}

}  // namespace partfeed::python
