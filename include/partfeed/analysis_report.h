#pragma once
// The part analysis that both command-line tools print with --analyze.

#include <string>

#include "partfeed/part.h"
#include "partfeed/push_function.h"
#include "partfeed/export.h"

namespace partfeed {

// A readable report: hull, each stable orientation with its exact contact
// normal, angle, basin and probability, and the symmetry order.
PARTFEED_API std::string analysis_text(const Part& part, const Push_function& push);

// One line of JSON: {"part": NAME, "stable_orientations": [{"index": 1,
// "contact_normal_deg": ..., "probability": ..., ...}, ...], "symmetry_order": k, ...}.
PARTFEED_API std::string analysis_json(const Part& part, const Push_function& push);

}  // namespace partfeed
