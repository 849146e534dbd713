#include "io/svg_arrow.h"

#include <cmath>

namespace partfeed {
namespace io {

void draw_arrow(Svg_writer& svg, Svg_point from, Svg_point to, double head, const Svg_style& style) {
  svg.line(from, to, style);
  const double a = std::atan2(to.y - from.y, to.x - from.x);
  const Svg_point left{to.x - head * std::cos(a - 0.45), to.y - head * std::sin(a - 0.45)};
  const Svg_point right{to.x - head * std::cos(a + 0.45), to.y - head * std::sin(a + 0.45)};
  Svg_style filled = style;
  filled.fill = style.stroke;
  filled.dash.clear();
  svg.polygon({to, left, right}, filled);
}

}  // namespace io
}  // namespace partfeed
