#pragma once
// A plotted function of an angle over one period, beside a drawing: the box
// that maps (angle, value) into drawing units, and its grid, axes, ticks and
// labels. Callers draw the curves and markers themselves, in the box's frame.

#include <string>

#include "io/drawing_scale.h"
#include "partfeed/svg_writer.h"

namespace partfeed {
namespace io {

// Grid lines, and anything drawn to read like them (a reference diagonal).
constexpr const char* plot_grid_colour = "#d5d8dc";

struct Plot_box {
  double x0, y0, width, height;  // lower-left corner and size, drawing units
  double x_max;                  // angle at the right edge, degrees (the left edge is 0)
  double y_max;                  // value at the top edge (the bottom edge is 0)

  Svg_point at(double angle_degrees, double value) const {
    return {x0 + angle_degrees / x_max * width, y0 + value / y_max * height};
  }
};

// A round tick step (1, 2, 2.5 or 5 times a power of ten) that cuts `range`
// into about `ticks` pieces; 1 when the range is not a positive number.
double nice_step(double range, int ticks);

// Grid lines, the frame and the tick labels: angles every `angle_step`
// degrees with a degree sign, values every `value_step` followed by
// `value_suffix`.
void draw_plot_axes(Svg_writer& svg, const Plot_box& box, const Drawing_scale& scale, int angle_step, double value_step,
                    const std::string& value_suffix = "");

// The title above the box, bold; a note, when given, between the two.
void draw_plot_title(Svg_writer& svg, const Plot_box& box, const Drawing_scale& scale, const std::string& title,
                     const std::string& note = "");

// What the angle axis shows, below its tick labels.
void draw_angle_axis_label(Svg_writer& svg, const Plot_box& box, const Drawing_scale& scale, const std::string& label);

// What the value axis shows, left of its tick labels, reading upwards.
void draw_value_axis_label(Svg_writer& svg, const Plot_box& box, const Drawing_scale& scale, const std::string& label);

}  // namespace io
}  // namespace partfeed
