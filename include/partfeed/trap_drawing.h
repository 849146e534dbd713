#pragma once
// A guillotine-trap design drawn (SVG), in the track frame of MODEL.md
// section 4: parts travel toward +x, the wall is y = 0, the track y > 0,
// part units throughout.
//
// Left, the track seen from above and to scale: the wall (class "wall"), the
// cut (group id "cut": the removed band, class "cut", between two lines at
// angle phi to the travel direction, class "cut-line", g apart, with phi and
// g marked), and one group per stable orientation (class "orientation passes"
// or "orientation falls", id "orientation-J") holding the part resting on the
// wall in that orientation (class "part": the part-frame outline turned by
// alpha_j about its center of mass, then moved so that its lowest point is on
// y = 0), its center of mass and its label; the orientations follow each
// other along the track, in index order, ahead of the cut. Orientations that
// the physical rule would carry across although the seed's rule rejects them
// are drawn dashed and marked "*".
//
// Right, F_safe over [0, 180) (Safe_function::samples()) with each stable
// orientation's marker at alpha_j + 90 - phi (mod 180), on the curve, a
// horizontal line at g and the band of widths that still feed, as in seed
// 003's Fig. 13 (group "safe-function").

#include <string>

#include "partfeed/guillotine_trap.h"
#include "partfeed/part.h"
#include "partfeed/safe_function.h"
#include "partfeed/export.h"

namespace partfeed {

// The whole SVG document. Throws Invalid_option when the design has no trap
// (status no_trap), and Limit_exceeded for a part reaching beyond 1e30 or
// within 1e-30 of its units from its center of mass (a drawing's numbers are
// read as single floats). Precondition: `safe` and `design` were made from `part`
// (the design carries every orientation the drawing needs).
PARTFEED_API std::string trap_design_svg(const Part& part, const Safe_function& safe, const Trap_design& design);

}  // namespace partfeed
