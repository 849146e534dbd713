#pragma once
// Options given to the C interface as JSON objects, read into the C++ option
// structs. The keys are the structs' field names, so that the JSON and the
// C++ documentation say the same thing. Strict, like the part reader: an
// unknown key, a key given twice, a wrong type or null is refused rather
// than ignored, so that a typo in a host program does not silently design
// with the defaults.

#include <cstddef>

#include "partfeed/fence_design.h"
#include "partfeed/fence_drawing.h"
#include "partfeed/guillotine_trap.h"

namespace partfeed::c_api {

// Each reader takes the options text (NULL, or blank, for "{}") and throws
// Invalid_option naming the key, or the JSON error's position. Ranges are
// left to the structs' own validation, except where noted.

struct Part_options {
  double symmetry_tolerance_degrees = default_symmetry_tolerance_degrees;  // checked: [0, 1)
};
Part_options read_part_options(const char* text);

Fence_options read_fence_options(const char* text);

Trap_options read_trap_options(const char* text);

Fence_drawing_options read_fence_drawing_options(const char* text);

// Trap drawings have no options yet; this refuses any key.
void read_trap_drawing_options(const char* text);

}  // namespace partfeed::c_api
