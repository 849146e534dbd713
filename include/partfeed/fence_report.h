#pragma once
// Fence designs as people and programs read them: a table, and one line of
// JSON in the belt frame of MODEL.md section 3 (push plans: the table frame).
// Angles in degrees (psi and f as in fence_design.h, contact normals in the
// part frame), rounded to 3 decimals in text and 6 in JSON. Precondition:
// `push` was built from `part` and the design or fences are for `push`; the
// part gives only its name. The text forms throw nothing but std::bad_alloc;
// the JSON forms also throw a std::exception (nlohmann::json::type_error)
// when part.name() is not valid UTF-8.

#include <optional>
#include <string>

#include "partfeed/fence_design.h"
#include "partfeed/part.h"
#include "partfeed/push_function.h"
#include "partfeed/export.h"

namespace partfeed {

// A few lines for people: the part's stable orientations and symmetry, then
// one row per fence (wall, f, psi, tolerance, tail margin, resting
// orientations; for a push plan direction, tolerance, resting), the final
// orientation, the smallest margin and the verification; or the reason no
// design exists. `noise`, when given, adds its share, labelled with
// `noise_sigma_degrees` (only printed).
PARTFEED_API std::string fence_design_text(const Part& part, const Push_function& push, const Fence_design& design,
                              const std::optional<Fence_noise_result>& noise = std::nullopt, double noise_sigma_degrees = 0);

// {"part": NAME, "status": "designed" | "no_design", "fences": [{"index",
//  "push_direction_deg", "wall", "fence_angle_deg", "tolerance_deg",
//  "admissible_push_direction_deg": [lo, hi], "push_direction_exact": [x, y],
//  "resting_orientations", "tail_margin_deg" (null in a push plan)}, ...],
//  "final": {"orientation", "contact_normal_deg", "symmetry_order",
//  "equivalent_orientations"} | null, "smallest_margin_deg", "verified",
//  "verification" | "reason", "stable_orientations": COUNT, "noise": {...}}
// on one line, without a newline.
PARTFEED_API std::string fence_design_json(const Part& part, const Push_function& push, const Fence_design& design,
                              const std::optional<Fence_noise_result>& noise = std::nullopt, double noise_sigma_degrees = 0);

// A check of given fences (fences_at + verify_fence_design), as a table or
// one line of JSON: {"part": NAME, "status": "orients" | "fails", "fences":
// [{"index", "push_direction_deg", "wall", "fence_angle_deg"}, ...],
// "verification": MESSAGE, "final_orientations": [...]}. The text calls the
// fences "set exactly", as fences_at makes them.
PARTFEED_API std::string fence_check_text(const Part& part, const std::vector<Fence>& fences, const Fence_verification& verification);
PARTFEED_API std::string fence_check_json(const Part& part, const std::vector<Fence>& fences, const Fence_verification& verification);

}  // namespace partfeed
