#pragma once
// A fence design laid out on a belt and drawn to scale (SVG), in the belt
// frame of MODEL.md section 3: the belt carries parts toward +y, the left
// wall is x = 0 and the right wall x = belt width, part units throughout.
//
// Layout rules (a drawing a workshop could build from, not an optimum):
// - a fence hangs from its wall at its nominal angle f; its straight section
//   ends in a curved tail, a circular arc of about one part diameter tangent
//   to it, that turns until parallel to the belt;
// - each fence's straight section crosses the path of the part's centre of
//   mass coming from the previous tail (or the entry) with room to spare, and
//   its tail leaves the part room to pass the far wall, in every orientation
//   that can rest on it; where possible it reaches past the belt's centre
//   line by a part radius;
// - fences follow each other along the belt in the order the part meets them,
//   each just clear of everything before it.

#include <string>
#include <vector>

#include "partfeed/fence_design.h"
#include "partfeed/part.h"
#include "partfeed/push_function.h"
#include "partfeed/export.h"

namespace partfeed {

struct Fence_drawing_options {
  // Belt width in part units. 0: about 3 part diameters, widened when the
  // design needs more room. Otherwise it must be finite and exceed
  // Part::diameter().
  double belt_width = 0;
};

struct Belt_point {
  double x = 0;
  double y = 0;
};

struct Fence_placement {
  int index = 0;  // Fence::index
  Wall wall = Wall::none;
  Belt_point mount;             // where the fence meets its wall
  Belt_point tail_start;        // end of the straight section
  Belt_point tail_center;       // the tail is an arc about this point
  double tail_radius = 0;       // one part diameter, or a third of the belt if less
  Belt_point tail_end;          // where the tail is parallel to the belt
  // The part leaving the tail, resting on the first of the fence's resting
  // orientations: centre of mass, and the rotation from the part frame to
  // the belt frame (its contact normal then points at the fence's wall).
  int resting_orientation = 0;  // 1-based
  Belt_point part_position;
  double part_rotation_degrees = 0;  // counter-clockwise, not reduced to [0, 360)
  // The straight section crosses the incoming path of the centre of mass
  // (from the entry or the previous tail), and by a quarter diameter or
  // more; the tail leaves every resting orientation room to pass the far
  // wall. A layout that fits has all three.
  bool catches_part = true;
  bool has_catch_margin = true;
  bool leaves_room = true;
};

struct Fence_layout {
  double belt_width = 0;
  bool belt_width_given = false;     // from the options, else the default
  // Narrowest belt on which the layout fits (search step: 1/20 diameter, up
  // to 100 diameters; 0 when none fits).
  double narrowest_fitting_belt = 0;
  bool fits = true;                  // every fence catches the part and leaves it room
  Belt_point entry;                  // centre of mass of an entering part (any orientation)
  double belt_begin_y = 0;           // the stretch of belt drawn
  double belt_end_y = 0;
  std::vector<Fence_placement> fences;
};

// Where the fences of `design` go on the belt (belt frame above, part units).
// Precondition: `push` was built from `part` and `design` from `push`. Throws
// Invalid_option when the design has no fences on walls (no_design, or a push
// plan) or when options.belt_width is negative, not finite, or (when not 0)
// not wider than the part, and Limit_exceeded for a part reaching beyond 1e30
// or within 1e-30 of its units from its center of mass (a drawing's numbers
// are read as single floats). A belt too narrow for the layout is not an
// error: fits is false.
PARTFEED_API Fence_layout fence_layout(const Part& part, const Push_function& push, const Fence_design& design,
                          const Fence_drawing_options& options = Fence_drawing_options());

// The layout drawn as an SVG document, with the radius and push functions
// beside it: walls (class "wall"), one group per fence (class "fence", id
// "fence-I") holding the fence, its label and the part leaving it, the part
// outlines (class "part": the entry and one per fence; "part-alternative":
// other orientations that can rest on a fence, drawn faintly), and a warning
// when the belt is too narrow for the layout. Throws as fence_layout.
PARTFEED_API std::string fence_design_svg(const Part& part, const Push_function& push, const Fence_design& design,
                             const Fence_drawing_options& options = Fence_drawing_options());

}  // namespace partfeed
