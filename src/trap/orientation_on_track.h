#pragma once
// A stable orientation resting against the track's wall (MODEL.md section
// 4): the part frame turned by alpha brings its contact normal to 270
// degrees. Shared by the designer and the independent check, which must
// agree on the frame.

#include <cmath>

#include "partfeed/guillotine_trap.h"

namespace partfeed::trap_detail {

// alpha in [0, 360) degrees.
inline double alpha_on_track_degrees(const Stable_orientation& s) {
  const double a = std::fmod(270.0 - s.contact_normal.degrees(), 360.0);
  return a < 0 ? a + 360.0 : a;
}

// Its description, before any trap is evaluated.
inline Trap_orientation orientation_on_track(const Stable_orientation& s) {
  Trap_orientation o;
  o.index = s.index;
  o.contact_normal_degrees = s.contact_normal.degrees();
  o.alpha_degrees = alpha_on_track_degrees(s);
  o.probability = s.probability;
  return o;
}

}  // namespace partfeed::trap_detail
