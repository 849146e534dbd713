#pragma once
// One exception type per kind of failure at the library boundary. "No design
// exists" is a result, not an error.

#include <stdexcept>
#include <string>
#include "partfeed/export.h"

namespace partfeed {

class PARTFEED_API Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The outline or the center of mass cannot describe a part (self-intersection,
// zero area, center of mass outside the hull, ...). The message names the
// offending vertices or edges by their 0-based index in the input.
class PARTFEED_API Invalid_part : public Error {
 public:
  using Error::Error;
};

// A part file could not be read: missing, unreadable, malformed. The message
// names the file and, where known, the JSON path or WKT position.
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
// size, search depth).
class PARTFEED_API Limit_exceeded : public Error {
 public:
  using Error::Error;
};

}  // namespace partfeed
