#include "io/part_outline_drawing.h"

#include <cmath>

#include "core/part_reach.h"
#include "io/radians.h"

namespace partfeed {
namespace io {

void check_drawable_size(const Part& part) { core::require_reach(part, 1e-30, 1e30, "a drawing"); }

std::vector<Svg_point> part_frame_points(const std::vector<Rational_point>& points, const Rational_point& center_of_mass) {
  std::vector<Svg_point> out;
  out.reserve(points.size());
  const double cx = center_of_mass.x.get_d(), cy = center_of_mass.y.get_d();
  for (const auto& v : points) out.push_back({v.x.get_d() - cx, v.y.get_d() - cy});
  return out;
}

std::vector<Svg_point> placed(const std::vector<Svg_point>& part_frame, double rotation_degrees, Svg_point at) {
  // Cosine and sine once for the whole outline.
  const double c = std::cos(radians(rotation_degrees)), s = std::sin(radians(rotation_degrees));
  std::vector<Svg_point> out;
  out.reserve(part_frame.size());
  for (const auto& p : part_frame) out.push_back({p.x * c - p.y * s + at.x, p.x * s + p.y * c + at.y});
  return out;
}

void draw_center_of_mass(Svg_writer& svg, Svg_point at, const Drawing_scale& scale) {
  svg.circle(at, scale.font * 0.12, Svg_style{"com", "none", 0, "black"});
}

}  // namespace io
}  // namespace partfeed
