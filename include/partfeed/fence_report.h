#pragma once
// Fence designs as people and programs read them: a table, and one line of
// JSON in the belt frame of MODEL.md section 3.

#include <optional>
#include <string>

#include "partfeed/fence_design.h"
#include "partfeed/part.h"
#include "partfeed/push_function.h"
#include "partfeed/export.h"

namespace partfeed {

PARTFEED_API std::string fence_design_text(const Part& part, const Push_function& push, const Fence_design& design,
                              const std::optional<Fence_noise_result>& noise = std::nullopt, double noise_sigma_degrees = 0);

// {"part": NAME, "status": "designed" | "no_design", "fences": [...],
//  "final": {...}, "verified": true, ...} on one line.
PARTFEED_API std::string fence_design_json(const Part& part, const Push_function& push, const Fence_design& design,
                              const std::optional<Fence_noise_result>& noise = std::nullopt, double noise_sigma_degrees = 0);

// A check of given fences (fences_at + verify_fence_design), as a table or
// one line of JSON: {"part": NAME, "status": "orients" | "fails", ...}.
PARTFEED_API std::string fence_check_text(const Part& part, const std::vector<Fence>& fences, const Fence_verification& verification);
PARTFEED_API std::string fence_check_json(const Part& part, const std::vector<Fence>& fences, const Fence_verification& verification);

}  // namespace partfeed
