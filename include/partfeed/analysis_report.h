#pragma once
// The part analysis that both command-line tools print with --analyze.
// Contact normals in degrees, part frame; hull, edges and center of mass in
// input coordinates. Precondition: `push` was built from `part`. The text form
// throws nothing but std::bad_alloc; the JSON form also throws a
// std::exception (nlohmann::json::type_error) when part.name() is not valid
// UTF-8.

#include <string>

#include "partfeed/part.h"
#include "partfeed/push_function.h"
#include "partfeed/export.h"

namespace partfeed {

// A readable report: area and center of mass, the hull (its vertices listed
// up to 12), each stable orientation with its exact contact normal, angle,
// basin, probability and radius, and the symmetry order.
PARTFEED_API std::string analysis_text(const Part& part, const Push_function& push);

// One line of JSON: {"part": NAME, "center_of_mass": [x, y], "hull": [[x, y],
// ...] (exact rationals as strings), "stable_orientations": [{"index": 1,
// "contact_normal_deg": ..., "probability": ..., ...}, ...], "symmetry_order": k, ...}.
PARTFEED_API std::string analysis_json(const Part& part, const Push_function& push);

}  // namespace partfeed
