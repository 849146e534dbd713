#pragma once
// The belt as the search sees it (MODEL.md section 3): for each wall, the
// open range of push directions it allows and the direction in which its
// tail releases the part.

#include <vector>

#include "partfeed/direction.h"
#include "partfeed/fence_design.h"

namespace partfeed::fence_detail {

struct Wall_model {
  Wall wall = Wall::none;
  Direction psi_low;   // open range (psi_low, psi_high) of push directions
  Direction psi_high;
  Direction exit;      // e_w: where the tail leaves the part, lag included
  // The tail turns the part counter-clockwise (left wall) or clockwise
  // (right wall); a lagging part drifts toward that side of its basin.
  bool tail_turns_ccw = true;
};

struct Belt_model {
  bool push_plan = false;      // one pseudo-wall, any turn, no tails
  std::vector<Wall_model> walls;

  static Belt_model from_options(const Fence_options& options);
};

// The fence-angle bounds the options allow, in degrees: (low, high), open.
struct Fence_angle_bounds {
  double low;
  double high;
};
Fence_angle_bounds fence_angle_bounds(const Fence_options& options);

}  // namespace partfeed::fence_detail
