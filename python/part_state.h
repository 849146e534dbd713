#pragma once
// A part as the Python module holds it: the Part, what its file said beside
// the geometry, its push function, and its safe function once a trap has
// been designed, shared by the designs made from it.

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "partfeed/part.h"
#include "partfeed/push_function.h"
#include "partfeed/safe_function.h"

namespace partfeed::python {

// A coordinate pair as exact text ("3/2", "-7", "0.1"), as the Python layer
// passes it: it turns ints, Fractions and floats into such text exactly.
using Text_point = std::pair<std::string, std::string>;

struct Part_state {
  Part part;
  std::string units;
  std::vector<std::string> warnings;  // e.g. unknown keys in the file, each prefixed with its source
  Push_function push;
  // Designs run with the GIL released; designs of one part take turns here,
  // designs of different parts run in parallel. A conservative choice: the
  // C++ objects may be shared (CGAL guards the refinement of its lazy exact
  // numbers with call_once, and the C interface's tests design one part
  // from several threads), but one part rarely needs two designs at once.
  std::mutex mutex;
  // Built by the first trap design (under `mutex`), so that further trap
  // designs of the part skip its construction and its table.
  std::optional<Safe_function> safe;

  Part_state(Part part, std::string units, std::vector<std::string> warnings, double symmetry_tolerance_degrees);
};

// The part in the file at `path` (JSON or WKT, as the CLIs read it).
std::shared_ptr<Part_state> part_from_file(const std::string& path, double symmetry_tolerance_degrees);

// The part described by `text` (JSON or WKT); `source` names it in messages
// and its stem is the default name.
std::shared_ptr<Part_state> part_from_text(const std::string& text, const std::string& source,
                                           double symmetry_tolerance_degrees);

// The part with this outline. Coordinates are parsed with parse_rational;
// a bad one throws Parse_error or Limit_exceeded naming it, e.g.
// "vertices[3][1]: invalid number ...".
std::shared_ptr<Part_state> part_from_outline(const std::vector<Text_point>& vertices,
                                              const std::optional<Text_point>& center_of_mass, const std::string& name,
                                              double symmetry_tolerance_degrees);

}  // namespace partfeed::python
