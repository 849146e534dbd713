#pragma once
// Guillotine traps (seed 003, MODEL.md section 4): a cut across a
// vibratory-bowl track between two parallel lines at angle phi to the travel
// direction, g apart, that lets the part pass in one stable orientation and
// drops it in every other.
//
// Track frame: parts travel toward +x, the wall is y = 0, the track y > 0,
// angles counter-clockwise from +x. Stable orientation j (numbered as in
// Push_function, 1-based) rests on the wall: the part frame is turned by
// alpha_j = 270 deg - (contact normal of j). Widths are in input units.
//
// The design is chosen on F_safe (Safe_function): every allowed cut angle is
// searched for the one at which the preferred orientation's safe width leads
// every other's by most; phi is then set at the middle of the range of
// angles over which that trap feeds, and the width at the middle of its
// range (above the strongest other orientation's safe width, up to the
// preferred one's). Among candidate angles of positive lead, one under which
// the physical rule also rejects every other orientation is preferred.
// Before it is returned an
// independent brute-force sweep in the track frame (no guillotine principle,
// no cones) confirms that the preferred orientation passes and every other
// falls, and checks every orientation under the physical rule too.

#include <cstddef>
#include <string>
#include <vector>

#include "partfeed/part.h"
#include "partfeed/push_function.h"
#include "partfeed/safe_function.h"
#include "partfeed/export.h"

namespace partfeed {

constexpr double default_min_trap_angle_degrees = 10;

struct Trap_options {
  // The stable orientation to feed (1-based); 0: the most probable one that
  // some trap can feed.
  int orientation = 0;
  // phi = 90 deg only (the gap trap of Berretty et al.).
  bool gap_only = false;
  // phi within [min_trap_angle_degrees, 180 - min_trap_angle_degrees];
  // 0 <= value < 90 (0: the open interval (0, 180)). The default keeps the
  // cut from running along the track: at 10 degrees its opening along the
  // track is already 5.8 times its width, and it grows without bound.
  double min_trap_angle_degrees = default_min_trap_angle_degrees;
};

// Throws Invalid_option naming the option for out-of-range values (a
// negative orientation, a min_trap_angle_degrees outside [0, 90) or not
// finite), and for an orientation past the part's last stable orientation.
PARTFEED_API void validate(const Trap_options& options, const Push_function& push);

struct PARTFEED_API Guillotine_trap {
  double phi_degrees = 90;  // angle of the cut's lines to the travel direction, in (0, 180)
  double width = 0;         // perpendicular distance between the lines, input units
  // With the other held: the cut still feeds for phi in [phi_min, phi_max]
  // (within the allowed angles) and for widths in (width_min, width_max].
  double phi_min_degrees = 90, phi_max_degrees = 90;
  double width_min = 0, width_max = 0;
  // Numeric, from the fields above; they throw nothing.
  double phi_tolerance_degrees() const;  // distance from phi to the nearer end of its range
  double width_tolerance() const;        // distance from width to the nearer end of its range
  double opening_length() const;         // the cut measured along the track: width / sin(phi)
};

struct Trap_orientation {
  int index = 0;                     // 1-based, as Push_function numbers them
  double contact_normal_degrees = 0; // part frame
  double alpha_degrees = 0;          // rotation from the part frame to the track, [0, 360)
  double probability = 0;            // how often parts arrive in this orientation
  // F_safe(alpha + 90 - phi) at the design's phi (no_separating_shift: at the
  // best phi found; the other no_trap reasons: not evaluated, 0).
  double safe_width = 0;
  bool passes = false;               // crosses the cut, under the seed's support-segment rule
  // Under the physical rule (C inside the convex hull of the part over the
  // track), from the brute-force sweep: true when this orientation would be
  // carried across the cut.
  bool physically_carried = false;
  // Brute-force bounds on F_safe at this orientation (support-segment rule).
  double sweep_width_lower = 0, sweep_width_upper = 0;
};

enum class Trap_status { designed, no_trap };

enum class No_trap_reason {
  none,
  parallel_stable_edges,   // the preferred orientation is 180 deg from another: F_safe cannot tell them apart
  no_separating_shift,     // no allowed phi gives the preferred orientation a wider safe width than all others
  single_orientation,      // only one stable orientation: nothing to reject (any trap narrower than F_safe feeds)
};

struct Trap_design {
  Trap_status status = Trap_status::no_trap;
  int preferred = 0;                       // the orientation fed (or asked for)
  std::vector<Trap_orientation> orientations;
  // designed: the trap. no_trap: width 0, phi the best found
  // (no_separating_shift) or 90 (no search made).
  Guillotine_trap trap;
  No_trap_reason reason = No_trap_reason::none;
  std::string message;                     // no_trap: why, in a sentence
  int parallel_to = 0;                     // parallel_stable_edges: the other orientation
  // no_separating_shift: at the best phi, the preferred orientation's safe
  // width minus the largest other one, capped at 0 so never positive (leads
  // below 1e-6 of the part's diameter count as ties); input units. Its
  // negation is how far short it falls, as the message says.
  double best_shortfall = 0;
  bool verified = false;                   // the brute-force sweep confirmed the design
  // Orientations that the seed's rule rejects but the physical rule carries
  // across (a design that relies on them falling is wrong in practice).
  std::vector<int> physical_disagreements;
};

// Designs the trap, or returns a no_trap result saying why (never an
// exception for "no trap"). With options.orientation 0 it tries the stable
// orientations from the most probable down and returns the first fed, else
// the most probable one's no_trap result. Precondition: `safe` and `push` were
// built from `part`. Throws Invalid_option for bad options (see validate),
// Limit_exceeded for a part more than 10^6 times as long as it is wide,
// reaching beyond 1e150 or within 1e-140 from its center of mass, or whose
// center of mass lies off an edge's line (of the outline or its hull) by
// less than 1e-12 of its diameter (its safe widths are beyond double
// precision, or the check's outline in doubles cannot tell on which side of
// the line C lies; checked only once a search is needed), and
// std::logic_error if the independent check rejects every
// candidate design (a bug in one of the two models).
//
// Completeness: the search proves, from F_safe's Lipschitz bound and its
// table, that no cut angle it did not examine closely can lead by more than
// the best found plus 2 r h (r the hull's radius, h the table step in
// radians: 0.9% of r), nor by more than the least lead when it finds none;
// it halves shift intervals down to 1/64 of a table step (0.004 degrees)
// and stops halving after 4,000 evaluations per orientation (the message
// says when that budget cut the search short; the grid scan and the
// refinement of the best candidates are not counted). Leads below 1e-6 of the part's
// diameter count as ties. The reported range of phi is proved to feed
// throughout, with the same bounds.
PARTFEED_API Trap_design design_guillotine_trap(const Part& part, const Push_function& push, const Safe_function& safe,
                                   const Trap_options& options = {});

// The independent check of a trap T(phi, width) for a part: for every stable
// orientation, whether it passes under both rules (brute-force sweep in the
// track frame) and the sweep's bounds on its safe width (its `safe_width` is
// the sweep's lower bound, at alpha + 90 - phi). `passes` is the sweep's
// verdict under the seed's rule, not F_safe's; width 0 is no cut, and every
// orientation passes. Precondition: `push` was built from `part`. Throws
// std::invalid_argument unless 0 < phi_degrees < 180 and width is finite and
// >= 0.
struct PARTFEED_API Trap_check {
  std::vector<Trap_orientation> orientations;
  // Preferred (1-based) passes, every other falls (support-segment rule);
  // false for an index that is not a stable orientation.
  bool feeds(int preferred) const;
};
PARTFEED_API Trap_check check_guillotine_trap(const Part& part, const Push_function& push, double phi_degrees, double width);

}  // namespace partfeed
