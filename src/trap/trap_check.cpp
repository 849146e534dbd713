// The independent check of a guillotine trap: the brute-force sweep of
// trap/safety_sweep.h, run in the track frame on the outline itself (no star
// hull, no support cones, no guillotine principle).

#include <cmath>

#include "partfeed/guillotine_trap.h"
#include "trap/orientation_on_track.h"
#include "trap/part_frame.h"
#include "trap/safety_sweep.h"

namespace partfeed {

namespace {

constexpr double degree = 3.14159265358979323846264338327950 / 180;

trap_check::Outline outline_of(const Part& part) {
  return {trap_detail::about_center_of_mass(part, part.vertices())};
}

}  // namespace

bool Trap_check::feeds(int preferred) const {
  bool fed = false;
  for (const auto& o : orientations) {
    if (o.index == preferred)
      fed = o.passes;
    else if (o.passes)
      return false;
  }
  return fed;
}

Trap_check check_guillotine_trap(const Part& part, const Push_function& push, double phi_degrees, double width) {
  using trap_check::Safety_rule;
  // One model of the outline (its rays cast once, in the part frame) serves
  // every orientation and both rules.
  const trap_check::Sweep_model model(outline_of(part));
  Trap_check check;
  for (const auto& s : push.stable_orientations()) {
    Trap_orientation o = trap_detail::orientation_on_track(s);
    const double alpha = o.alpha_degrees * degree, phi = phi_degrees * degree;
    o.passes = model.passes_trap(alpha, phi, width, Safety_rule::support_segment);
    o.physically_carried = model.passes_trap(alpha, phi, width, Safety_rule::physical);
    const trap_check::Width_bounds bounds =
        model.safe_width(alpha + (90 - phi_degrees) * degree, Safety_rule::support_segment);
    o.sweep_width_lower = bounds.lower;
    o.sweep_width_upper = bounds.upper;
    o.safe_width = bounds.lower;
    check.orientations.push_back(o);
  }
  return check;
}

}  // namespace partfeed
