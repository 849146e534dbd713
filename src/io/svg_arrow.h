#pragma once
// An arrow on a drawing: a line with a filled head at its end.

#include "partfeed/svg_writer.h"

namespace partfeed {
namespace io {

// A line from `from` to `to` in `style`, and a head `head` long at `to`,
// filled with the line's colour and never dashed.
void draw_arrow(Svg_writer& svg, Svg_point from, Svg_point to, double head, const Svg_style& style);

}  // namespace io
}  // namespace partfeed
