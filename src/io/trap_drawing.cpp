#include "partfeed/trap_drawing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "io/drawing_scale.h"
#include "io/function_plot.h"
#include "io/label_text.h"
#include "io/number_format.h"
#include "io/part_outline_drawing.h"
#include "io/radians.h"
#include "io/svg_arrow.h"
#include "partfeed/errors.h"
#include "partfeed/svg_writer.h"

namespace partfeed {

namespace {

using io::degrees_text;
using io::Drawing_scale;
using io::length_text;
using io::Plot_box;
using io::radians;

double wrap_180(double degrees) {
  double a = std::fmod(degrees, 180.0);
  if (a < 0) a += 180.0;
  return a >= 180.0 ? 0.0 : a;
}

struct Palette {
  const char* track = "#ececec";
  const char* wall = "#404040";
  const char* cut = "#34495e";
  const char* cut_fill = "#acb3ba";  // cut over track, as if 35% opaque
  const char* pass_line = "#1e8449";
  const char* pass_fill = "#abebc6";
  const char* fall_line = "#a93226";
  const char* fall_fill = "#f5b7b1";
  const char* curve = "#1b4f72";
  const char* band = "#fcf3cf";
  const char* width_line = "#d68910";
};

// The part of a convex polygon with x <= limit (one Sutherland-Hodgman step).
std::vector<Svg_point> clipped_polygon(const std::vector<Svg_point>& polygon, double limit) {
  std::vector<Svg_point> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Svg_point p = polygon[i], q = polygon[(i + 1) % polygon.size()];
    const bool p_in = p.x <= limit, q_in = q.x <= limit;
    if (p_in) out.push_back(p);
    if (p_in != q_in) {
      const double t = (limit - p.x) / (q.x - p.x);
      out.push_back({limit, p.y + t * (q.y - p.y)});
    }
  }
  return out;
}

// The segment cut to x <= limit; false when nothing is left.
bool clip_segment(Svg_point& p, Svg_point& q, double limit) {
  if (p.x > limit && q.x > limit) return false;
  auto cut = [&](Svg_point& outside, const Svg_point& inside) {
    const double t = (limit - inside.x) / (outside.x - inside.x);
    outside = {limit, inside.y + t * (outside.y - inside.y)};
  };
  if (p.x > limit) cut(p, q);
  if (q.x > limit) cut(q, p);
  return true;
}

struct Placed_part {
  const Trap_orientation* orientation = nullptr;
  std::vector<Svg_point> outline;  // track frame
  Svg_point com;
  double x_low = 0, x_high = 0, height = 0;
};

void draw_safe_function(Svg_writer& svg, const Safe_function& safe, const Trap_design& design, double x0, double top,
                        double height, const Drawing_scale& s, const Palette& c) {
  const Guillotine_trap& trap = design.trap;
  const std::vector<double>& samples = safe.samples();
  double high = trap.width_max;
  for (double w : samples) high = std::max(high, w);
  for (const auto& o : design.orientations) high = std::max(high, o.safe_width);
  if (!(high > 0)) high = 1;
  const double y_step = io::nice_step(high, 4);
  const double width = 5.0 * s.unit;
  const Plot_box box{x0, top - height, width, height, 180, std::ceil(high * 1.08 / y_step) * y_step};

  svg.begin_group("safe-function");
  // Widths that still feed: (width_min, width_max].
  svg.polygon({box.at(0, trap.width_min), box.at(180, trap.width_min), box.at(180, trap.width_max), box.at(0, trap.width_max)},
              Svg_style{"feeding-widths", "none", 0, c.band});
  io::draw_plot_axes(svg, box, s, 45, y_step);

  // The curve, closed over the period.
  std::vector<Svg_point> curve;
  curve.reserve(samples.size() + 1);
  for (std::size_t k = 0; k < samples.size(); ++k)
    curve.push_back(box.at(static_cast<double>(k) * Safe_function::sample_step_degrees(), samples[k]));
  if (!samples.empty()) curve.push_back(box.at(180, samples.front()));
  svg.polyline(curve, Svg_style{"safe", c.curve, s.line * 1.5});

  // The trap's width.
  svg.line(box.at(0, trap.width), box.at(180, trap.width), Svg_style{"trap-width", c.width_line, s.line * 1.5, "none", 1, {s.line * 6, s.line * 3}});
  Svg_text_style g_label{"label", s.font * 0.85};
  g_label.anchor = Svg_anchor::start;
  g_label.fill = c.width_line;
  const Svg_point g_end = box.at(180, trap.width);
  svg.text({g_end.x + s.font * 0.4, g_end.y - s.font * 0.3}, "g = " + length_text(trap.width), g_label);

  // Markers at alpha_j + 90 - phi, labels stacked where they would overlap.
  struct Marker {
    double x;
    const Trap_orientation* o;
  };
  std::vector<Marker> markers;
  const double shift = 90 - trap.phi_degrees;
  for (const auto& o : design.orientations) markers.push_back({wrap_180(o.alpha_degrees + shift), &o});
  std::sort(markers.begin(), markers.end(), [](const Marker& a, const Marker& b) { return a.x < b.x; });
  Svg_text_style number{"marker-label", s.font * 0.85};
  number.anchor = Svg_anchor::middle;
  number.bold = true;
  const double label_room = s.font * 1.2 / box.width * 180.0;  // degrees one label needs
  double previous_x = -std::numeric_limits<double>::infinity();
  int stacked = 0;
  for (const Marker& m : markers) {
    stacked = m.x - previous_x < label_room ? stacked + 1 : 0;
    previous_x = m.x;
    const bool passes = m.o->passes;
    const char* line_colour = passes ? c.pass_line : c.fall_line;
    const Svg_point foot = box.at(m.x, 0), head = box.at(m.x, m.o->safe_width);
    svg.line(foot, head, Svg_style{"marker-line", line_colour, s.line, "none", 1, {s.line * 3, s.line * 3}});
    svg.circle(head, s.font * 0.28, Svg_style{passes ? "marker passes" : "marker falls", line_colour, s.line, passes ? c.pass_fill : c.fall_fill});
    Svg_text_style t = number;
    t.fill = line_colour;
    svg.text({head.x, head.y + s.font * (0.55 + 1.0 * stacked)}, std::to_string(m.o->index), t);
  }

  io::draw_plot_title(svg, box, s, "safe function F_safe (period 180\u00b0)",
                      "orientation j marked at \u03b1_j + 90\u00b0 \u2212 \u03c6; it passes iff its marker is on or above g");
  io::draw_angle_axis_label(svg, box, s, "\u03b1 + 90\u00b0 \u2212 \u03c6, degrees (gap-trap orientation)");
  io::draw_value_axis_label(svg, box, s, "safe width, part units");
  svg.end_group();
}

}  // namespace

std::string trap_design_svg(const Part& part, const Safe_function& safe, const Trap_design& design) {
  if (design.status != Trap_status::designed)
    throw Invalid_option("a trap drawing needs a design; this one has none (" + design.message + ")");
  io::check_drawable_size(part);
  const Guillotine_trap& trap = design.trap;
  const double diameter = part.diameter();
  const Drawing_scale s(diameter);
  const Palette c;
  Svg_writer svg(diameter / 2000);
  svg.set_title("guillotine trap for " + part.name() + ": phi " + decimal(trap.phi_degrees, 1) + " degrees, g " +
                length_text(trap.width));

  // The part in each stable orientation, resting on the wall, one after another.
  const std::vector<Svg_point> part_frame = io::part_frame_points(part.vertices(), part.center_of_mass());
  const double gap = 0.3 * diameter;
  std::vector<Placed_part> parts;
  double cursor = 0, tallest = 0;
  for (const Trap_orientation& o : design.orientations) {
    Placed_part placed;
    placed.orientation = &o;
    double x_low = std::numeric_limits<double>::infinity(), x_high = -x_low, y_low = x_low, y_high = -x_low;
    const std::vector<Svg_point> turned = io::placed(part_frame, o.alpha_degrees, {0, 0});
    for (const auto& r : turned) {
      x_low = std::min(x_low, r.x), x_high = std::max(x_high, r.x);
      y_low = std::min(y_low, r.y), y_high = std::max(y_high, r.y);
    }
    const Svg_point move{cursor - x_low, -y_low};
    for (const auto& r : turned) placed.outline.push_back({r.x + move.x, r.y + move.y});
    placed.com = move;
    placed.x_low = cursor;
    placed.x_high = cursor + x_high - x_low;
    placed.height = y_high - y_low;
    tallest = std::max(tallest, placed.height);
    cursor = placed.x_high + gap;
    parts.push_back(std::move(placed));
  }

  // The cut: between two lines at phi, g apart, across the track [0, track_width].
  const double track_width = 1.25 * tallest;
  const double phi = radians(trap.phi_degrees);
  const double run = track_width * std::cos(phi) / std::sin(phi);  // x offset of a line over the track's width
  const double opening = trap.opening_length();
  const double cut_x = cursor + gap + std::max(0.0, -run);
  const Svg_point a0{cut_x, 0}, a1{cut_x + run, track_width};
  const Svg_point b0{cut_x + opening, 0}, b1{cut_x + opening + run, track_width};
  // A cut nearly parallel to the track is drawn only over a stretch of it.
  const double cut_begin = std::min(a0.x, a1.x), cut_end = std::max(b0.x, b1.x);
  const double drawn_length = 8 * diameter;
  const bool truncated = cut_end - cut_begin > drawn_length;
  const double x_limit = truncated ? cut_begin + drawn_length : cut_end;
  const double track_begin = -gap, track_end = x_limit + 0.8 * diameter;

  svg.begin_group("track");
  svg.polygon({{track_begin, 0}, {track_end, 0}, {track_end, track_width}, {track_begin, track_width}},
              Svg_style{"track-surface", "none", 0, c.track});
  svg.line({track_begin, track_width}, {track_end, track_width}, Svg_style{"track-edge", "#999", s.line, "none", 1, {s.line * 6, s.line * 4}});
  const double wall_thickness = s.line * 6;
  svg.polygon({{track_begin, -wall_thickness}, {track_end, -wall_thickness}, {track_end, 0}, {track_begin, 0}},
              Svg_style{"wall", "none", 0, c.wall});
  svg.end_group();

  svg.begin_group("cut", "cut");
  svg.polygon(clipped_polygon({a0, b0, b1, a1}, x_limit), Svg_style{"cut", "none", 0, c.cut_fill});
  const Svg_style cut_line{"cut-line", c.cut, s.line * 2};
  for (auto [p, q] : {std::pair{a0, a1}, std::pair{b0, b1}})
    if (clip_segment(p, q, x_limit)) svg.line(p, q, cut_line);
  Svg_text_style label{"label", s.font * 0.85};
  const Svg_style dimension{"dimension", "black", s.line};
  if (!truncated) {
    // g, perpendicular between the lines at mid-height.
    const Svg_point mid{cut_x + run / 2, track_width / 2};
    const Svg_point normal{std::sin(phi), -std::cos(phi)};
    const Svg_point across{mid.x + trap.width * normal.x, mid.y + trap.width * normal.y};
    const Svg_point centre{(mid.x + across.x) / 2, (mid.y + across.y) / 2};
    io::draw_arrow(svg, centre, across, s.font * 0.35, dimension);
    io::draw_arrow(svg, centre, mid, s.font * 0.35, dimension);
    svg.text({across.x + normal.x * s.font * 0.5 + s.font * 0.4, across.y + normal.y * s.font * 0.5 - s.font * 0.35},
             "g = " + length_text(trap.width), label);
    // phi, from the travel direction to the first line.
    const double r = std::min(0.35 * diameter, 0.8 * track_width);
    Svg_path angle;
    angle.move_to({cut_x + r, 0}).arc_to(a0, trap.phi_degrees, true);
    svg.path(angle, dimension);
  }
  Svg_text_style below = label;
  below.anchor = Svg_anchor::middle;
  const double below_x = truncated ? (cut_begin + x_limit) / 2 : (a0.x + b0.x) / 2;
  svg.text({below_x, -wall_thickness - s.font * 1.2}, "\u03c6 = " + degrees_text(trap.phi_degrees), below);
  svg.text({below_x, -wall_thickness - s.font * 2.2}, "opening g / sin \u03c6 = " + length_text(opening), below);
  if (truncated) {
    Svg_text_style warning = label;
    warning.fill = c.fall_line;
    svg.text({cut_begin, -wall_thickness - s.font * 3.4}, "the cut is nearly parallel to the track and runs on beyond this drawing",
             warning);
  }
  svg.end_group();

  // The parts.
  Svg_text_style index_label{"part-label", s.font * 0.9};
  index_label.anchor = Svg_anchor::middle;
  index_label.bold = true;
  bool any_disagreement = false;
  for (const Placed_part& p : parts) {
    const Trap_orientation& o = *p.orientation;
    const bool disagrees = std::find(design.physical_disagreements.begin(), design.physical_disagreements.end(), o.index) !=
                           design.physical_disagreements.end();
    any_disagreement = any_disagreement || disagrees;
    svg.begin_group(o.passes ? "orientation passes" : "orientation falls", "orientation-" + std::to_string(o.index));
    Svg_style outline{"part", o.passes ? c.pass_line : c.fall_line, s.line * 1.5, o.passes ? c.pass_fill : c.fall_fill};
    if (disagrees) outline.dash = {s.line * 6, s.line * 4};
    svg.polygon(p.outline, outline);
    io::draw_center_of_mass(svg, p.com, s);
    Svg_text_style t = index_label;
    t.fill = o.passes ? c.pass_line : c.fall_line;
    const double centre = (p.x_low + p.x_high) / 2;
    svg.text({centre, -wall_thickness - s.font * 1.2}, std::to_string(o.index) + (disagrees ? "*" : ""), t);
    Svg_text_style verdict = t;
    verdict.bold = false;
    verdict.size = s.font * 0.75;
    svg.text({centre, -wall_thickness - s.font * 2.2},
             std::string(o.passes ? "passes" : "falls") + ", \u03b1 " + degrees_text(o.alpha_degrees), verdict);
    svg.end_group();
  }

  // Travel direction, above the track.
  const double travel_y = track_width + 0.35 * diameter;
  io::draw_arrow(svg, {0, travel_y}, {0.8 * diameter, travel_y}, s.font * 0.5, Svg_style{"travel", c.wall, s.line * 2});
  Svg_text_style travel{"label", s.font * 0.85};
  svg.text({0.8 * diameter + s.font * 0.6, travel_y - s.font * 0.3}, "travel (+x)", travel);

  // Title and notes.
  Svg_text_style heading{"title", s.font * 1.3};
  heading.bold = true;
  const double top = travel_y + s.font * 4.4;
  svg.text({track_begin, top},
           part.name() + ": guillotine trap \u03c6 = " + degrees_text(trap.phi_degrees) + ", g = " + length_text(trap.width) +
               ", feeds orientation " + std::to_string(design.preferred),
           heading);
  Svg_text_style note{"note", s.font * 0.85};
  svg.text({track_begin, top - s.font * 1.5},
           "\u03c6 in [" + degrees_text(trap.phi_min_degrees) + ", " + degrees_text(trap.phi_max_degrees) + "], g in (" +
               length_text(trap.width_min) + ", " + length_text(trap.width_max) +
               "]; seen from above, to scale, part units; wall at y = 0; green passes, red falls",
           note);
  if (any_disagreement)
    svg.text({track_begin, top - s.font * 2.7},
             "* dashed: rejected by the support-segment rule but would be carried across (physical rule)", note);

  // Beside the track, from the travel arrow down to the labels under the wall.
  const double plot_height = std::max(1.8 * diameter, travel_y + wall_thickness + s.font * 2.4);
  draw_safe_function(svg, safe, design, track_end + 1.2 * diameter, travel_y, plot_height, s, c);
  return svg.document(s.unit * 0.3, 1400);
}

}  // namespace partfeed
