#pragma once
// Guillotine-trap designs as people and programs read them: a table, and one
// line of JSON, in the track frame of MODEL.md section 4 (travel toward +x,
// the wall on y = 0, angles counter-clockwise from +x, widths in input units).
// Angles rounded to 3 decimals in text and 6 in JSON, widths to about 5 and 10
// significant digits of the part's diameter. Precondition: `push` was built
// from `part` and `design` by design_guillotine_trap for them, with `options`;
// the part gives its name and scale. The text forms throw nothing but
// std::bad_alloc; the JSON form also throws a std::exception
// (nlohmann::json::type_error) when part.name() is not valid UTF-8.

#include <string>

#include "partfeed/guillotine_trap.h"
#include "partfeed/part.h"
#include "partfeed/push_function.h"
#include "partfeed/export.h"

namespace partfeed {

// "parallel_stable_edges", "no_separating_shift", "single_orientation" ("none"
// for none): a static string, never null, as in the JSON.
PARTFEED_API const char* no_trap_reason_name(No_trap_reason reason);

// Every stable orientation (index, contact normal, alpha on the track,
// probability, safe width at the design's phi, passes or falls; a mark and a
// footnote for orientations the physical rule would carry across), then the
// trap (phi and g with their ranges and tolerances, the opening along the
// track) and the brute-force verification; or the reason no trap exists.
// `options` only words the header (how the orientation was chosen, which cut
// angles were allowed). When no allowed phi separates the preferred
// orientation, the safe widths shown are those at the best phi found.
PARTFEED_API std::string trap_design_text(const Part& part, const Push_function& push, const Trap_design& design,
                             const Trap_options& options = {});

// {"part": NAME, "status": "designed" | "no_trap", "preferred": p,
//  "feed_rate", "orientation_requested",
//  "stable_orientations": [{"index", "contact_normal_deg", "alpha_deg",
//  "probability", "safe_width", "passes", "physically_carried"}, ...] (the
//  last two null unless designed, safe_width null when not evaluated),
//  "trap": {"phi_deg", "width", "phi_range_deg": [lo, hi], "width_range": [lo, hi],
//  "phi_tolerance_deg", "width_tolerance", "opening_length"} | null,
//  "verified": bool, "physical_disagreements": [...], ...} on one line.
// no_trap adds "reason", "message" and, by reason, "parallel_to" or
// "best_phi_deg" and "best_shortfall" (<= 0, as Trap_design has it).
PARTFEED_API std::string trap_design_json(const Part& part, const Push_function& push, const Trap_design& design,
                             const Trap_options& options = {});

}  // namespace partfeed
