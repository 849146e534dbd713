#pragma once
// fence_design --check: verify fences given by their angles, such as a
// published design or a belt already built.

#include <string>
#include <vector>

#include "common/analyze.h"
#include "partfeed/fence_design.h"

namespace partfeed::cli {

// `angles` is a comma-separated list of fence angles f in degrees, in the
// order the part meets them (push directions psi with --unconstrained), read
// exactly. Returns 0 when the fences orient every part, 1 when they do not.
int check_fences(const std::vector<std::string>& files, const std::string& angles, const Fence_options& options,
                 Output_format format, double symmetry_tolerance_degrees);

}  // namespace partfeed::cli
