#pragma once
// A part on a drawing: its outline in the part frame (centre of mass at the
// origin, in doubles), turned and moved to where the drawing shows it.

#include <vector>

#include "io/drawing_scale.h"
#include "partfeed/part.h"
#include "partfeed/rational.h"
#include "partfeed/svg_writer.h"

namespace partfeed {
namespace io {

// Throws Limit_exceeded for a part a drawing cannot show: one whose hull
// reaches beyond 1e30 or within 1e-30 of its units from its centre of mass
// (SVG viewers read numbers as single-precision floats, and the drawing's
// sizes follow the part's diameter, which must be a finite double).
void check_drawable_size(const Part& part);

// `points` relative to `center_of_mass`.
std::vector<Svg_point> part_frame_points(const std::vector<Rational_point>& points, const Rational_point& center_of_mass);

// Part-frame points turned counter-clockwise about the centre of mass, which
// then goes to `at`.
std::vector<Svg_point> placed(const std::vector<Svg_point>& part_frame, double rotation_degrees, Svg_point at);

// The black dot that marks a centre of mass.
void draw_center_of_mass(Svg_writer& svg, Svg_point at, const Drawing_scale& scale);

}  // namespace io
}  // namespace partfeed
