#include "io/function_plot.h"

#include <cmath>

#include "io/label_text.h"

namespace partfeed {
namespace io {

double nice_step(double range, int ticks) {
  const double raw = range / ticks;
  if (!(raw > 0) || !std::isfinite(raw)) return 1;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

void draw_plot_axes(Svg_writer& svg, const Plot_box& box, const Drawing_scale& scale, int angle_step, double value_step,
                    const std::string& value_suffix) {
  const Svg_style grid{"grid", plot_grid_colour, scale.line * 0.5};
  for (int t = angle_step; t < box.x_max; t += angle_step) svg.line(box.at(t, 0), box.at(t, box.y_max), grid);
  // The relative slack keeps a grid line off the frame's top edge when
  // y_max is a multiple of the step up to rounding.
  for (double v = value_step; v < box.y_max - 1e-9 * box.y_max; v += value_step)
    svg.line(box.at(0, v), box.at(box.x_max, v), grid);
  svg.polygon({box.at(0, 0), box.at(box.x_max, 0), box.at(box.x_max, box.y_max), box.at(0, box.y_max)},
              Svg_style{"axes", "#555", scale.line});
  Svg_text_style tick{"tick", scale.font * 0.8};
  tick.anchor = Svg_anchor::middle;
  for (int t = 0; t <= box.x_max; t += angle_step) {
    const Svg_point p = box.at(t, 0);
    svg.text({p.x, p.y - scale.font * 1.1}, std::to_string(t) + "\u00b0", tick);
  }
  tick.anchor = Svg_anchor::end;
  for (double v = 0; v <= box.y_max * (1 + 1e-9); v += value_step) {
    const Svg_point p = box.at(0, v);
    svg.text({p.x - scale.font * 0.3, p.y - scale.font * 0.3}, length_text(v) + value_suffix, tick);
  }
}

void draw_plot_title(Svg_writer& svg, const Plot_box& box, const Drawing_scale& scale, const std::string& title,
                     const std::string& note) {
  Svg_text_style heading{"plot-title", scale.font};
  heading.bold = true;
  const double top = box.y0 + box.height;
  svg.text({box.x0, top + scale.font * (note.empty() ? 0.6 : 1.9)}, title, heading);
  if (!note.empty()) svg.text({box.x0, top + scale.font * 0.6}, note, Svg_text_style{"note", scale.font * 0.8});
}

void draw_angle_axis_label(Svg_writer& svg, const Plot_box& box, const Drawing_scale& scale, const std::string& label) {
  Svg_text_style axis{"axis-label", scale.font * 0.9};
  axis.anchor = Svg_anchor::middle;
  svg.text({box.x0 + box.width / 2, box.y0 - scale.font * 2.4}, label, axis);
}

void draw_value_axis_label(Svg_writer& svg, const Plot_box& box, const Drawing_scale& scale, const std::string& label) {
  Svg_text_style axis{"axis-label", scale.font * 0.9};
  axis.anchor = Svg_anchor::middle;
  axis.rotation_degrees = 90;
  svg.text({box.x0 - scale.font * 3.6, box.y0 + box.height / 2}, label, axis);
}

}  // namespace io
}  // namespace partfeed
