#pragma once
// Part files: JSON and WKT POLYGON (both described in docs/FORMATS.md).
// Coordinates are read from their text exactly; nothing passes through binary
// floating point. The part readers' messages start with the file name (the
// `source` or path given). A UTF-8 byte-order mark, UTF-16 or text that is
// empty or blank is a Parse_error. The readers check the syntax and the
// limits, not the geometry: Part's constructor does that.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "partfeed/part.h"
#include "partfeed/rational.h"
#include "partfeed/export.h"

namespace partfeed {

// What a part file says, before the geometry is checked.
struct Part_description {
  std::string name;       // "name" key, else the file's stem
  std::string units;      // "units" key, else "mm" (WKT: always "mm"); Part does not keep it
  std::vector<Rational_point> vertices;           // as written, input coordinates, canonical
  std::optional<Rational_point> center_of_mass;   // "center_of_mass" key (WKT: none)
  std::vector<std::string> warnings;  // e.g. unknown top-level keys; each starts with the source name
};

// An exact rational from text: an integer ("-12"), a decimal with optional
// exponent ("0.1", ".5", "5.", "2.5e-3"), or a fraction ("3/8", "-7/2"; a sign
// only before p). Throws Parse_error for anything else (white space, "nan",
// "inf", "0x10", "1/0", ...), quoting the text. Throws Limit_exceeded for an
// exponent beyond +-100000, or when the value (a fraction: p and q as written)
// needs more than `max_bits` numerator plus denominator bits; both are decided
// from the digit counts before any large number is built.
PARTFEED_API Rational parse_rational(const std::string& text, std::size_t max_bits = Part_limits().max_coordinate_bits);

// Parse JSON part text. `source` names the file in messages and gives the
// default name (its stem). Errors name the JSON path, e.g. "vertices[3][1]".
// Unknown top-level keys are not errors but warnings. Throws Parse_error
// (invalid JSON, a missing "vertices", a wrong type, a duplicate key, a bad
// number), or Limit_exceeded for more than limits.max_vertices vertices, a
// coordinate beyond limits.max_coordinate_bits, or nesting deeper than 256
// levels (checked while reading, so an oversized vertex list is refused
// before it is stored).
PARTFEED_API Part_description parse_part_json(const std::string& text, const std::string& source,
                                 const Part_limits& limits = Part_limits());

// Parse WKT "POLYGON((x y, x y, ...))" text (outer ring only: holes are
// refused; a closing repeat of the first vertex is dropped). Decimals only:
// fractions such as 3/8 are refused, as not WKT. The name is the stem of
// `source`. Errors give the 1-based character position. Throws Parse_error,
// or Limit_exceeded for more than limits.max_vertices vertices or a
// coordinate beyond limits.max_coordinate_bits.
PARTFEED_API Part_description parse_part_wkt(const std::string& text, const std::string& source,
                                const Part_limits& limits = Part_limits());

// Parse part text in either format: WKT when its first non-blank text is
// "POLYGON" (any case), JSON otherwise. `source` names it in messages. Throws
// as the parser it chooses.
PARTFEED_API Part_description parse_part_text(const std::string& text, const std::string& source,
                                 const Part_limits& limits = Part_limits());

// Reads a file whole (there is no file-size limit), then parse_part_text
// with `path` as the source. Throws Parse_error for missing, unreadable or
// malformed files and directories, Limit_exceeded beyond `limits`.
PARTFEED_API Part_description read_part_description(const std::string& path, const Part_limits& limits = Part_limits());

// The Part that `description` describes (its vertices, center of mass and
// name, checked against `limits`), for text that did not come from a file:
// Invalid_part and Limit_exceeded messages start with `source`, as the
// readers' own messages do. The description's warnings and units are left
// to the caller (Part keeps neither).
PARTFEED_API Part part_from_description(Part_description description, const std::string& source,
                                        const Part_limits& limits = Part_limits());

// read_part_description, then the Part with the file's name, center of mass
// and `limits`. Throws Parse_error and Limit_exceeded as
// read_part_description does, and Invalid_part for bad geometry; every
// message starts with the path. When `warnings` is given, the file's warnings
// (such as unknown keys) are appended to it, each starting with the path (as the
// readers word them), before the geometry is checked.
PARTFEED_API Part load_part(const std::string& path, const Part_limits& limits = Part_limits(),
               std::vector<std::string>* warnings = nullptr);

}  // namespace partfeed
