#pragma once
// Part files: JSON (docs/FORMATS.md) and WKT POLYGON. Coordinates are read
// from their text exactly; nothing passes through binary floating point.

#include <optional>
#include <string>
#include <vector>

#include "partfeed/part.h"
#include "partfeed/rational.h"

namespace partfeed {

// What a part file says, before the geometry is checked.
struct Part_description {
  std::string name;       // "name" key, else the file's stem
  std::string units;      // "units" key, else "mm"
  std::vector<Rational_point> vertices;
  std::optional<Rational_point> center_of_mass;
  std::vector<std::string> warnings;  // e.g. unknown top-level keys
};

// An exact rational from text: an integer ("-12"), a decimal with optional
// exponent ("0.1", "2.5e-3"), or a fraction ("3/8", "-7/2"). Throws
// Parse_error for anything else, and Limit_exceeded when the value would need
// more than `max_bits` bits.
Rational parse_rational(const std::string& text, std::size_t max_bits = Part_limits().max_coordinate_bits);

// Parse JSON part text. `source` names the file in messages. Errors name the
// JSON path, e.g. "vertices[3][1]". Throws Parse_error or Limit_exceeded.
Part_description parse_part_json(const std::string& text, const std::string& source,
                                 const Part_limits& limits = Part_limits());

// Parse WKT "POLYGON((x y, x y, ...))" text (outer ring only; a closing
// repeat of the first vertex is dropped). Throws Parse_error.
Part_description parse_part_wkt(const std::string& text, const std::string& source,
                                const Part_limits& limits = Part_limits());

// Reads a file: WKT when its first non-blank text is "POLYGON" (any case),
// JSON otherwise. Throws Parse_error for missing, unreadable or malformed files.
Part_description read_part_description(const std::string& path, const Part_limits& limits = Part_limits());

// read_part_description, then the Part (throws Invalid_part for bad geometry).
Part load_part(const std::string& path, const Part_limits& limits = Part_limits());

}  // namespace partfeed
