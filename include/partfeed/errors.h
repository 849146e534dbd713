#pragma once
// One exception type per kind of failure at the library boundary. "No design
// exists" is a result, not an error. A broken precondition of a call (a zero
// vector for a Direction, a phi outside (0, 180) for check_guillotine_trap)
// throws a std exception instead, std::invalid_argument or std::logic_error,
// and each function's comment says which.

#include <stdexcept>
#include <string>
#include "partfeed/export.h"

namespace partfeed {

// Base of the four below: catch it to catch any of them.
class PARTFEED_API Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The outline or the center of mass cannot describe a part (self-intersection,
// zero area, center of mass outside the hull, ...). Where vertices or edges are
// at fault the message names them by their 0-based index in the input.
class PARTFEED_API Invalid_part : public Error {
 public:
  using Error::Error;
};

// A part file or a number could not be read: missing, unreadable, malformed.
// A part reader's message names the file and, where known, the JSON path or
// WKT position; parse_rational's quotes the text.
class PARTFEED_API Parse_error : public Error {
 public:
  using Error::Error;
};

// An option value is out of range or contradicts another option.
class PARTFEED_API Invalid_option : public Error {
 public:
  using Error::Error;
};

// The input is valid but exceeds a documented limit (vertex count, coordinate
// size, JSON nesting, fence search depth or states, a trap part's aspect ratio).
class PARTFEED_API Limit_exceeded : public Error {
 public:
  using Error::Error;
};

}  // namespace partfeed
