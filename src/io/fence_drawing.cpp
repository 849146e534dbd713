#include "partfeed/fence_drawing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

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
using io::length_text;
using io::pi;
using io::placed;
using io::radians;

Svg_point to_svg(Belt_point p) { return {p.x, p.y}; }

// ---------------------------------------------------------------------------
// Layout across the belt. Each fence's reach L (distance from its own wall to
// its tail's end) is one unknown; consecutive fences are linked by "the
// straight section crosses the incoming path of the centre of mass", and each
// reach is capped by "the part passes the far wall". Reaches are chained, so
// intervals propagate forward and values are picked backward.

struct Fence_needs {
  Wall wall = Wall::left;
  double angle_radians = 0;   // |f|
  double tail_reach = 0;      // how far the tail carries across the belt: rho (1 - sin|f|)
  double widest = 0;          // widest resting orientation, across the belt
  double com_nearest = 0;     // least and greatest distance from the contact line to the centre of mass
  double com_farthest = 0;
  std::vector<std::size_t> resting;  // 0-based stable orientations
};

struct Layout_rules {
  double belt_width = 0;
  double part_radius = 0;     // half the diameter
  double part_reach = 0;      // farthest hull vertex from the centre of mass
  double catch_margin = 0;    // how far past the incoming centre-of-mass path a straight section reaches
  double clearance = 0;       // room left between a passing part and the far wall
  double tail_radius = 0;
};

struct Reaches {
  double entry = 0;              // entering centre of mass, distance from the first fence's wall
  std::vector<double> fence;     // L per fence
};

struct Interval {
  double low = 0;
  double high = 0;
};

// Constraint of unknown i on unknown i - 1: same wall, L_i >= L_{i-1} + a;
// opposite walls, L_i >= a - L_{i-1}.
struct Link {
  bool same_wall = true;
  double a = 0;
};

struct Chain {
  std::vector<Interval> bounds;    // own bounds, unknown 0 is the entry
  std::vector<Link> links;         // links[i] ties unknown i to i - 1 (links[0] unused)
  std::vector<double> preferred;
};

Chain chain_for(const std::vector<Fence_needs>& needs, const Layout_rules& rules, bool entry_free) {
  const double w = rules.belt_width;
  Chain chain;
  const double entry_low = entry_free ? rules.part_reach + rules.clearance : w / 2;
  const double entry_high = entry_free ? w - rules.part_reach - rules.clearance : w / 2;
  chain.bounds.push_back({entry_low, entry_high});
  chain.links.push_back({});
  chain.preferred.push_back(w / 2);
  for (std::size_t i = 0; i < needs.size(); ++i) {
    const Fence_needs& n = needs[i];
    const double to_tip = rules.catch_margin + n.tail_reach;
    chain.bounds.push_back({n.tail_reach + 0.02 * w, w - n.widest - rules.clearance});
    if (i == 0) {
      chain.links.push_back({true, to_tip});
    } else if (needs[i - 1].wall == n.wall) {
      chain.links.push_back({true, needs[i - 1].com_farthest + to_tip});
    } else {
      chain.links.push_back({false, w - needs[i - 1].com_nearest + to_tip});
    }
    chain.preferred.push_back(w / 2 + rules.part_radius + n.tail_reach);
  }
  return chain;
}

std::optional<std::vector<double>> solve(const Chain& chain) {
  const std::size_t n = chain.bounds.size();
  const double slack = 1e-9 * (1 + std::abs(chain.bounds[0].high));
  std::vector<Interval> feasible(n);
  feasible[0] = chain.bounds[0];
  if (feasible[0].low > feasible[0].high + slack) return std::nullopt;
  for (std::size_t i = 1; i < n; ++i) {
    const Link& link = chain.links[i];
    const double from_previous = link.same_wall ? feasible[i - 1].low + link.a : link.a - feasible[i - 1].high;
    feasible[i] = {std::max(chain.bounds[i].low, from_previous), chain.bounds[i].high};
    if (feasible[i].low > feasible[i].high + slack) return std::nullopt;
  }
  std::vector<double> value(n);
  value[n - 1] = std::clamp(chain.preferred[n - 1], feasible[n - 1].low, std::max(feasible[n - 1].low, feasible[n - 1].high));
  for (std::size_t i = n - 1; i-- > 0;) {
    Interval allowed = feasible[i];
    const Link& next = chain.links[i + 1];
    if (next.same_wall)
      allowed.high = std::min(allowed.high, value[i + 1] - next.a);
    else
      allowed.low = std::max(allowed.low, next.a - value[i + 1]);
    value[i] = std::clamp(chain.preferred[i], allowed.low, std::max(allowed.low, allowed.high));
  }
  return value;
}

// When nothing fits: each fence as close to catching the part as the far wall allows.
std::vector<double> best_effort(const Chain& chain) {
  std::vector<double> value(chain.bounds.size());
  const Interval& entry = chain.bounds[0];
  // Parts enter as near the first fence's wall as they fit, so that it catches them.
  value[0] = entry.low <= entry.high ? entry.low : chain.preferred[0];
  for (std::size_t i = 1; i < value.size(); ++i) {
    const Link& link = chain.links[i];
    const double needed = link.same_wall ? value[i - 1] + link.a : link.a - value[i - 1];
    value[i] = std::max(std::min(std::max(needed, chain.bounds[i].low), chain.bounds[i].high), chain.bounds[i].low);
  }
  return value;
}

Layout_rules rules_for(double belt_width, double diameter, double part_reach) {
  Layout_rules rules;
  rules.belt_width = belt_width;
  rules.part_radius = diameter / 2;
  rules.part_reach = part_reach;
  rules.catch_margin = diameter / 4;
  rules.clearance = diameter / 10;
  rules.tail_radius = std::min(diameter, belt_width / 3);
  return rules;
}

std::vector<Fence_needs> needs_for(const std::vector<Fence_needs>& base, const Layout_rules& rules) {
  std::vector<Fence_needs> needs = base;
  for (auto& n : needs) n.tail_reach = rules.tail_radius * (1 - std::sin(n.angle_radians));
  return needs;
}

std::optional<std::vector<double>> fitting_reaches(const std::vector<Fence_needs>& base, const Layout_rules& rules) {
  const auto needs = needs_for(base, rules);
  if (auto fixed_entry = solve(chain_for(needs, rules, false))) return fixed_entry;
  return solve(chain_for(needs, rules, true));
}

// ---------------------------------------------------------------------------
// Along the belt: each fence (with the parts leaving it) is moved up until it
// clears, column by column across the belt, everything placed before it.

class Skyline {
 public:
  Skyline(double belt_width, std::size_t columns)
      : width_(belt_width), top_(columns, -std::numeric_limits<double>::infinity()) {}

  double step() const { return width_ / static_cast<double>(top_.size()) / 2; }

  void add(const std::vector<Svg_point>& samples, double dy) {
    for (const auto& p : samples) {
      double& t = top_[column(p.x)];
      t = std::max(t, p.y + dy);
    }
  }
  // The smallest shift up that puts `samples` `gap` above the skyline.
  double clearance_shift(const std::vector<Svg_point>& samples, double gap) const {
    std::vector<double> bottom(top_.size(), std::numeric_limits<double>::infinity());
    for (const auto& p : samples) {
      double& b = bottom[column(p.x)];
      b = std::min(b, p.y);
    }
    double shift = -std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < top_.size(); ++c)
      if (std::isfinite(bottom[c]) && std::isfinite(top_[c])) shift = std::max(shift, top_[c] - bottom[c] + gap);
    return shift;
  }
  double highest() const {
    double h = -std::numeric_limits<double>::infinity();
    for (double t : top_) h = std::max(h, t);
    return h;
  }

 private:
  std::size_t column(double x) const {
    const double c = std::floor(x / width_ * static_cast<double>(top_.size()));
    return static_cast<std::size_t>(std::clamp(c, 0.0, static_cast<double>(top_.size() - 1)));
  }
  double width_;
  std::vector<double> top_;
};

void add_segment_samples(std::vector<Svg_point>& out, Svg_point a, Svg_point b, double step) {
  const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / step)));
  for (int k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
  }
}

std::vector<Svg_point> closed_samples(const std::vector<Svg_point>& polygon, double step) {
  std::vector<Svg_point> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) add_segment_samples(out, polygon[i], polygon[(i + 1) % polygon.size()], step);
  return out;
}

double tail_start_angle(const Fence_placement& f) {
  return std::atan2(f.tail_start.y - f.tail_center.y, f.tail_start.x - f.tail_center.x) * 180.0 / pi;
}

double tail_end_angle(const Fence_placement& f) { return f.wall == Wall::left ? 0.0 : 180.0; }

std::vector<Svg_point> fence_samples(const Fence_placement& f, double step) {
  std::vector<Svg_point> out;
  add_segment_samples(out, to_svg(f.mount), to_svg(f.tail_start), step);
  const double start = tail_start_angle(f), end = tail_end_angle(f);
  double sweep = f.wall == Wall::left ? end - start : start - end;
  sweep = std::fmod(sweep + 720.0, 360.0);
  const double arc_length = radians(sweep) * f.tail_radius;
  const int n = std::max(2, static_cast<int>(std::ceil(arc_length / step)));
  for (int k = 0; k <= n; ++k) {
    const double a = radians(start + (f.wall == Wall::left ? 1 : -1) * sweep * k / n);
    out.push_back({f.tail_center.x + f.tail_radius * std::cos(a), f.tail_center.y + f.tail_radius * std::sin(a)});
  }
  return out;
}

void check_drawable(const Part& part, const Fence_design& design, const Fence_drawing_options& options) {
  if (design.status != Fence_design::Status::designed || design.fences.empty())
    throw Invalid_option("a fence drawing needs a design; this one has none (" + design.reason + ")");
  io::check_drawable_size(part);
  for (const Fence& f : design.fences)
    if (f.wall == Wall::none) throw Invalid_option("a push plan (no belt, no walls) has no fence layout to draw");
  if (!std::isfinite(options.belt_width) || options.belt_width < 0)
    throw Invalid_option("belt width must be a positive number of part units");
  if (options.belt_width > 0 && options.belt_width <= part.diameter())
    throw Invalid_option("belt width " + length_text(options.belt_width) + " is not wider than the part (diameter " +
                         length_text(part.diameter()) + ")");
}

std::vector<std::size_t> resting_indices(const Fence& fence, const Fence_design& design, const Push_function& push) {
  std::vector<std::size_t> out;
  for (int k : fence.resting_orientations)
    if (k >= 1 && static_cast<std::size_t>(k) <= push.size()) out.push_back(static_cast<std::size_t>(k - 1));
  if (out.empty() && design.final_orientation >= 1) out.push_back(static_cast<std::size_t>(design.final_orientation - 1));
  if (out.empty()) out.push_back(0);
  return out;
}

}  // namespace

Fence_layout fence_layout(const Part& part, const Push_function& push, const Fence_design& design,
                          const Fence_drawing_options& options) {
  check_drawable(part, design, options);
  const double diameter = part.diameter();
  const std::vector<Svg_point> hull = io::part_frame_points(push.hull(), push.center_of_mass());
  double part_reach = 0;
  for (const auto& p : hull) part_reach = std::max(part_reach, std::hypot(p.x, p.y));

  const auto& stable = push.stable_orientations();
  std::vector<Fence_needs> base;
  for (const Fence& fence : design.fences) {
    Fence_needs n;
    n.wall = fence.wall;
    n.angle_radians = radians(std::abs(fence.fence_angle_degrees));
    n.resting = resting_indices(fence, design, push);
    n.com_nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j : n.resting) {
      const double r = stable[j].radius;
      n.widest = std::max(n.widest, r + push.radius(stable[j].contact_normal.radians() + pi));
      n.com_nearest = std::min(n.com_nearest, r);
      n.com_farthest = std::max(n.com_farthest, r);
    }
    base.push_back(n);
  }

  Fence_layout layout;
  // The narrowest belt that fits, on a grid of 1/20 diameter.
  const double grid = diameter / 20;
  for (int k = 21; k <= 2000; ++k) {
    const double w = grid * k;
    if (fitting_reaches(base, rules_for(w, diameter, part_reach))) {
      layout.narrowest_fitting_belt = w;
      break;
    }
  }

  double width = options.belt_width;
  layout.belt_width_given = width > 0;
  if (!layout.belt_width_given) {
    // Three diameters, rounded up to two significant digits of the diameter;
    // wider only if the design needs it.
    const double unit = std::pow(10.0, std::floor(std::log10(diameter)) - 1);
    width = std::ceil(std::max(3 * diameter, layout.narrowest_fitting_belt) / unit) * unit;
  }
  layout.belt_width = width;
  const Layout_rules rules = rules_for(width, diameter, part_reach);
  const auto needs = needs_for(base, rules);
  std::optional<std::vector<double>> reaches = fitting_reaches(base, rules);
  layout.fits = reaches.has_value();
  if (!reaches) reaches = best_effort(chain_for(needs, rules, true));
  const std::vector<double>& value = *reaches;

  // Entry and fences across the belt (y still local to each fence).
  const Wall first_wall = needs.front().wall;
  layout.entry = {first_wall == Wall::left ? value[0] : width - value[0], 0};
  for (std::size_t i = 0; i < needs.size(); ++i) {
    const Fence_needs& n = needs[i];
    const double side = n.wall == Wall::left ? 1 : -1;
    const double wall_x = n.wall == Wall::left ? 0 : width;
    const double reach = value[i + 1];
    const double to_tip = reach - n.tail_reach;
    const double a = n.angle_radians;
    Fence_placement f;
    f.index = design.fences[i].index;
    f.wall = n.wall;
    f.mount = {wall_x, 0};
    f.tail_start = {wall_x + side * to_tip, to_tip * std::tan(a)};
    f.tail_radius = rules.tail_radius;
    f.tail_center = {f.tail_start.x - side * f.tail_radius * std::sin(a), f.tail_start.y + f.tail_radius * std::cos(a)};
    f.tail_end = {f.tail_center.x + side * f.tail_radius, f.tail_center.y};
    const std::size_t j = n.resting.front();
    f.resting_orientation = static_cast<int>(j + 1);
    const double exit_direction = n.wall == Wall::left ? 0.0 : 180.0;  // e_i
    f.part_rotation_degrees = exit_direction + 180.0 - stable[j].contact_normal.degrees();
    f.part_position = {f.tail_end.x + side * stable[j].radius, f.tail_end.y};

    // Checked on the values as chosen (they hold whenever the layout fits).
    const double slack = 1e-9 * width;
    const double incoming = i == 0 ? value[0]
                            : needs[i - 1].wall == n.wall ? value[i] + needs[i - 1].com_farthest
                                                          : width - value[i] - needs[i - 1].com_nearest;
    f.catches_part = to_tip + slack >= incoming;
    f.has_catch_margin = to_tip + slack >= incoming + rules.catch_margin;
    f.leaves_room = reach <= width - n.widest - rules.clearance + slack;
    layout.fences.push_back(f);
  }

  // Along the belt.
  Skyline skyline(width, 800);
  const double step = skyline.step();
  std::vector<Svg_point> entry_disc;
  for (int k = 0; k < 72; ++k) {
    const double a = 2 * pi * k / 72;
    entry_disc.push_back({layout.entry.x + part_reach * std::cos(a), layout.entry.y + part_reach * std::sin(a)});
  }
  skyline.add(closed_samples(entry_disc, step), 0);
  const double gap = 0.3 * diameter;
  for (std::size_t i = 0; i < layout.fences.size(); ++i) {
    Fence_placement& f = layout.fences[i];
    std::vector<Svg_point> samples = fence_samples(f, step);
    for (std::size_t j : needs[i].resting) {
      const double rotation = (f.wall == Wall::left ? 0.0 : 180.0) + 180.0 - stable[j].contact_normal.degrees();
      const double side = f.wall == Wall::left ? 1 : -1;
      const auto outline = closed_samples(placed(hull, rotation, {f.tail_end.x + side * stable[j].radius, f.tail_end.y}), step);
      samples.insert(samples.end(), outline.begin(), outline.end());
    }
    const double shift = skyline.clearance_shift(samples, gap);
    skyline.add(samples, shift);
    for (Belt_point* p : {&f.mount, &f.tail_start, &f.tail_center, &f.tail_end, &f.part_position}) p->y += shift;
  }
  double lowest = layout.entry.y - part_reach;
  for (const auto& f : layout.fences) lowest = std::min(lowest, f.mount.y);
  layout.belt_begin_y = lowest - 0.5 * diameter;
  layout.belt_end_y = skyline.highest() + diameter;
  return layout;
}

// ---------------------------------------------------------------------------
// Drawing.

namespace {

struct Palette {
  const char* belt = "#ececec";
  const char* wall = "#404040";
  const char* fence = "#a93226";
  const char* wedge = "#f5b7b1";
  const char* part_fill = "#aed6f1";
  const char* part_line = "#1b4f72";
  const char* contact = "#e67e22";
  const char* path = "#7f8c8d";
  const char* warning = "#c0392b";
};

double text_width(const std::string& text, double size) {
  std::size_t n = 0;
  for (char c : text)
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++n;
  return 0.55 * size * static_cast<double>(n);
}

// Where a vertical line x meets a fence first (lowest), if it does.
std::optional<double> crossing_height(const Fence_placement& f, double x, double step) {
  const auto samples = fence_samples(f, step);
  std::optional<double> best;
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
    const Svg_point a = samples[i], b = samples[i + 1];
    if ((a.x - x) * (b.x - x) > 0 || a.x == b.x) continue;
    const double t = (x - a.x) / (b.x - a.x);
    const double y = a.y + t * (b.y - a.y);
    if (!best || y < *best) best = y;
  }
  return best;
}

// Both plots of the panel: one turn of theta, the title above.
void draw_plot_frame(Svg_writer& svg, const io::Plot_box& box, const io::Drawing_scale& s, const std::string& title,
                     const std::string& y_label, double y_step, const std::string& y_suffix) {
  io::draw_plot_axes(svg, box, s, 90, y_step, y_suffix);
  io::draw_plot_title(svg, box, s, title);
  io::draw_value_axis_label(svg, box, s, y_label);
}

void draw_push_function_panel(Svg_writer& svg, const Push_function& push, const Fence_design& design, double x0, double top,
                              const io::Drawing_scale& s, const Palette& c) {
  const auto& stable = push.stable_orientations();
  const double width = 4.6 * s.unit, height = 2.3 * s.unit;
  svg.begin_group("push-function");

  // r(theta), 720 samples.
  double r_high = 0;
  std::vector<double> r(721);
  for (int k = 0; k <= 720; ++k) {
    r[k] = push.radius(radians(k * 0.5));
    r_high = std::max(r_high, r[k]);
  }
  const double r_step = io::nice_step(r_high, 4);
  const io::Plot_box rbox{x0, top - height, width, height, 360, std::ceil(r_high * 1.05 / r_step) * r_step};
  draw_plot_frame(svg, rbox, s, "radius function r(\u03b8)", "r(\u03b8), part units", r_step, "");
  std::vector<Svg_point> curve;
  for (int k = 0; k <= 720; ++k) curve.push_back(rbox.at(k * 0.5, r[k]));
  svg.polyline(curve, Svg_style{"radius", c.part_line, s.line * 1.5});

  const io::Plot_box fbox{x0, top - 2 * height - 1.6 * s.unit, width, height, 360, 360};
  draw_plot_frame(svg, fbox, s, "push function F(\u03b8)", "F(\u03b8), degrees", 90, "\u00b0");
  svg.line(fbox.at(0, 0), fbox.at(360, 360), Svg_style{"diagonal", io::plot_grid_colour, s.line, "none", 1, {s.line * 4, s.line * 4}});

  // Basin boundaries (unstable orientations) on both plots.
  const Svg_style boundary{"basin-boundary", c.path, s.line * 0.7, "none", 1, {s.line * 5, s.line * 4}};
  for (std::size_t j = 0; j < push.size(); ++j) {
    const double m = push.maximum(j).degrees();
    svg.line(rbox.at(m, 0), rbox.at(m, rbox.y_max), boundary);
    svg.line(fbox.at(m, 0), fbox.at(m, fbox.y_max), boundary);
  }

  // F as steps: each basin [begin, end) maps to its stable orientation.
  struct Step {
    double from, to, value;
  };
  std::vector<Step> steps;
  for (const auto& o : stable) {
    const double b = o.basin.begin().degrees(), w = o.basin.width_degrees(), v = o.contact_normal.degrees();
    if (b + w <= 360.0) {
      steps.push_back({b, b + w, v});
    } else {
      steps.push_back({b, 360.0, v});
      steps.push_back({0.0, b + w - 360.0, v});
    }
  }
  std::sort(steps.begin(), steps.end(), [](const Step& a, const Step& b) { return a.from < b.from; });
  std::vector<Svg_point> staircase;
  for (const Step& st : steps) {
    staircase.push_back(fbox.at(st.from, st.value));
    staircase.push_back(fbox.at(st.to, st.value));
  }
  svg.polyline(staircase, Svg_style{"push", c.fence, s.line * 1.8});

  Svg_text_style number{"stable-label", s.font * 0.85};
  number.anchor = Svg_anchor::middle;
  number.bold = true;
  for (const auto& o : stable) {
    const double theta = o.contact_normal.degrees();
    const auto& finals = design.verification.final_orientations;
    const bool final = o.index == design.final_orientation || std::find(finals.begin(), finals.end(), o.index) != finals.end();
    const Svg_style mark{"stable", final ? c.fence : c.part_line, s.line, final ? c.contact : "white"};
    const Svg_point rp = rbox.at(theta, o.radius);
    svg.circle(rp, s.font * 0.28, mark);
    svg.text({rp.x, rp.y + s.font * 0.55}, std::to_string(o.index), number);
    const Svg_point fp = fbox.at(theta, theta);
    svg.circle(fp, s.font * 0.28, mark);
    svg.text({fp.x, fp.y + s.font * 0.55}, std::to_string(o.index), number);
  }

  io::draw_angle_axis_label(svg, fbox, s, "\u03b8: contact normal in the part frame, degrees");

  // Legend of stable orientations.
  Svg_text_style legend{"legend", s.font * 0.8};
  double y = fbox.y0 - s.font * 4.0;
  svg.text({x0, y}, "stable orientations (numbered): contact normal, basin, probability; filled: final", legend);
  const std::size_t shown = std::min<std::size_t>(stable.size(), 12);
  for (std::size_t j = 0; j < shown; ++j) {
    const auto& o = stable[j];
    y -= s.font * 1.15;
    svg.text({x0, y},
             std::to_string(o.index) + ": " + degrees_text(o.contact_normal.degrees()) + ", [" +
                 degrees_text(o.basin.begin().degrees()) + ", " + degrees_text(o.basin.end().degrees()) + "), p = " +
                 decimal(o.probability, 3),
             legend);
  }
  if (shown < stable.size()) {
    y -= s.font * 1.15;
    svg.text({x0, y}, "... and " + std::to_string(stable.size() - shown) + " more (see --analyze)", legend);
  }
  svg.end_group();
}

}  // namespace

std::string fence_design_svg(const Part& part, const Push_function& push, const Fence_design& design,
                             const Fence_drawing_options& options) {
  const Fence_layout layout = fence_layout(part, push, design, options);
  const double diameter = part.diameter();
  const double width = layout.belt_width;
  const auto& stable = push.stable_orientations();
  const std::vector<Svg_point> outline = io::part_frame_points(part.vertices(), push.center_of_mass());
  double part_reach = 0;
  for (const auto& p : outline) part_reach = std::max(part_reach, std::hypot(p.x, p.y));

  const io::Drawing_scale s(std::max(diameter, width / 3));
  const Palette c;
  Svg_writer svg(diameter / 2000);
  svg.set_title("fence design for " + part.name());

  // Belt and walls.
  svg.begin_group("belt");
  const double y0 = layout.belt_begin_y, y1 = layout.belt_end_y;
  svg.polygon({{0, y0}, {width, y0}, {width, y1}, {0, y1}}, Svg_style{"belt-surface", "none", 0, c.belt});
  const Svg_style wall{"wall", c.wall, s.line * 5};
  svg.line({0, y0}, {0, y1}, wall);
  svg.line({width, y0}, {width, y1}, wall);
  svg.end_group();

  // Labels beside the walls, stacked so that they never overlap.
  const double line_gap = s.font * 1.25;
  double left_free = -std::numeric_limits<double>::infinity(), right_free = left_free;
  auto label = [&](Wall side, double y, const std::vector<std::string>& lines, bool first_bold) {
    double& free = side == Wall::left ? left_free : right_free;
    const double block = line_gap * static_cast<double>(lines.size() - 1);
    const double baseline = std::max(y + block / 2, free + block + s.font * 0.4);
    free = baseline + s.font * 1.2;
    Svg_text_style t{"label", s.font};
    t.anchor = side == Wall::left ? Svg_anchor::end : Svg_anchor::start;
    const double x = side == Wall::left ? -s.font * 0.8 : width + s.font * 0.8;
    for (std::size_t k = 0; k < lines.size(); ++k) {
      Svg_text_style style = t;
      style.bold = first_bold && k == 0;
      if (k > 0) style.size = s.font * 0.85;
      svg.text({x, baseline - line_gap * static_cast<double>(k)}, lines[k], style);
    }
  };
  double right_label_width = 0;

  const Svg_style part_style{"part", c.part_line, s.line * 1.5, c.part_fill};
  const Svg_style com_path{"com-path", c.path, s.line, "none", 1, {s.line * 6, s.line * 4}};
  Svg_text_style part_number{"part-label", s.font * 0.8};
  part_number.anchor = Svg_anchor::middle;
  part_number.bold = true;
  const double step = width / 1600;

  // Entry.
  svg.begin_group("entry");
  svg.circle(to_svg(layout.entry), part_reach, Svg_style{"entry-reach", c.part_line, s.line, "none", 1, {s.line * 4, s.line * 4}});
  svg.polygon(placed(outline, 0, to_svg(layout.entry)), part_style);
  io::draw_center_of_mass(svg, to_svg(layout.entry), s);
  if (const auto hit = crossing_height(layout.fences.front(), layout.entry.x, step))
    svg.line(to_svg(layout.entry), {layout.entry.x, *hit}, com_path);
  svg.end_group();
  label(Wall::left, layout.entry.y, {"entry", "any orientation", "(input outline shown)"}, true);

  // Fences, each with the part leaving it.
  for (std::size_t i = 0; i < layout.fences.size(); ++i) {
    const Fence_placement& f = layout.fences[i];
    const Fence& fence = design.fences[i];
    const bool left = f.wall == Wall::left;
    svg.begin_group("fence", "fence-" + std::to_string(f.index));

    // Admissible angles: a wedge at the mount.
    if (fence.tolerance_degrees > 0) {
      double low = fence.admissible_low_degrees, high = fence.admissible_high_degrees;
      if (high < low) high += 360;
      const double offset = left ? -270.0 : -90.0;  // push direction to fence direction from the mount
      const double length = std::hypot(f.tail_start.x - f.mount.x, f.tail_start.y - f.mount.y);
      const double radius = std::min(0.6 * s.unit, 0.5 * length);
      std::vector<Svg_point> wedge{to_svg(f.mount)};
      for (int k = 0; k <= 48; ++k) {
        const double a = radians(low + offset + (high - low) * k / 48.0);
        wedge.push_back({f.mount.x + radius * std::cos(a), f.mount.y + radius * std::sin(a)});
      }
      svg.polygon(wedge, Svg_style{"tolerance", "none", 0, c.wedge, 0.7});
    }

    Svg_path line;
    line.move_to(to_svg(f.mount)).line_to(to_svg(f.tail_start)).arc_to(to_svg(f.tail_center), left ? 0.0 : 180.0, left);
    svg.path(line, Svg_style{"fence-line", c.fence, s.line * 4});

    // Push direction psi, at the middle of the straight section.
    const Svg_point mid{(f.mount.x + f.tail_start.x) / 2, (f.mount.y + f.tail_start.y) / 2};
    const double psi = radians(fence.push_direction_degrees);
    io::draw_arrow(svg, mid, {mid.x + 0.35 * s.unit * std::cos(psi), mid.y + 0.35 * s.unit * std::sin(psi)}, s.font * 0.35,
          Svg_style{"push-direction", c.fence, s.line * 1.5});

    // The part leaving the tail: the first resting orientation solid, the others faint.
    const std::vector<int>& resting = fence.resting_orientations;
    for (std::size_t k = 1; k < resting.size(); ++k) {
      const auto j = static_cast<std::size_t>(resting[k] - 1);
      if (j >= stable.size()) continue;
      const double rotation = (left ? 0.0 : 180.0) + 180.0 - stable[j].contact_normal.degrees();
      const Belt_point at{f.tail_end.x + (left ? 1 : -1) * stable[j].radius, f.tail_end.y};
      svg.polygon(placed(outline, rotation, to_svg(at)), Svg_style{"part-alternative", c.part_line, s.line * 1.5, "none", 0.6, {s.line * 5, s.line * 4}});
    }
    svg.polygon(placed(outline, f.part_rotation_degrees, to_svg(f.part_position)), part_style);
    const auto& o = stable[static_cast<std::size_t>(f.resting_orientation - 1)];
    const auto edge = placed(io::part_frame_points({o.edge_begin, o.edge_end}, push.center_of_mass()), f.part_rotation_degrees,
                             to_svg(f.part_position));
    svg.line(edge[0], edge[1], Svg_style{"contact-edge", c.contact, s.line * 4});
    io::draw_center_of_mass(svg, to_svg(f.part_position), s);
    svg.text({f.part_position.x, f.part_position.y + s.font * 0.35}, std::to_string(f.resting_orientation), part_number);

    // Path of the centre of mass to the next fence, or off the belt.
    if (i + 1 < layout.fences.size()) {
      if (const auto hit = crossing_height(layout.fences[i + 1], f.part_position.x, step))
        svg.line(to_svg(f.part_position), {f.part_position.x, *hit}, com_path);
    } else {
      io::draw_arrow(svg, to_svg(f.part_position), {f.part_position.x, layout.belt_end_y - 0.15 * diameter}, s.font * 0.5, com_path);
    }

    std::vector<std::string> lines{"fence " + std::to_string(f.index) + ", f = " + degrees_text(fence.fence_angle_degrees) +
                                       ", \u00b1" + degrees_text(fence.tolerance_degrees),
                                   std::string(left ? "left" : "right") + " wall at y = " + length_text(f.mount.y) +
                                       ", \u03c8 = " + degrees_text(fence.push_direction_degrees)};
    const std::string margin = "tail margin " + degrees_text(fence.tail_margin_degrees) + "; ";
    if (resting.size() > 1)
      lines.push_back(margin + "leaves on " + std::to_string(f.resting_orientation) + ", one of " +
                      std::to_string(resting.size()) + " (others dashed)");
    else
      lines.push_back(margin + "leaves on " + std::to_string(f.resting_orientation));
    if (!f.catches_part)
      lines.push_back("misses the incoming path of the centre of mass!");
    else if (!f.has_catch_margin)
      lines.push_back("crosses the incoming path by less than 1/4 diameter");
    if (!f.leaves_room) lines.push_back("part may not pass the far wall!");
    if (!left)
      for (const auto& text : lines) right_label_width = std::max(right_label_width, text_width(text, s.font));
    label(f.wall, f.mount.y, lines, true);
    svg.end_group();
  }

  // Belt travel, below the belt.
  io::draw_arrow(svg, {width / 2, y0 - 1.1 * s.unit}, {width / 2, y0 - 0.2 * s.unit}, s.font * 0.5,
        Svg_style{"belt-travel", c.wall, s.line * 2});
  Svg_text_style travel{"label", s.font * 0.85};
  svg.text({width / 2 + s.font * 0.6, y0 - 0.8 * s.unit}, "belt travel (+y)", travel);

  // Title and notes.
  const auto& last = layout.fences.back();
  Svg_text_style heading{"title", s.font * 1.3};
  heading.bold = true;
  double title_y = y1 + s.font * 4.2;
  const double title_x = svg.lower_left().x;
  const std::string symmetric =
      design.symmetry_order > 1 ? " (or one of its " + std::to_string(design.symmetry_order) + " symmetric equivalents)" : "";
  svg.text({title_x, title_y}, part.name() + ": " + std::to_string(layout.fences.size()) +
                                   (layout.fences.size() == 1 ? " fence" : " fences") + ", parts leave on orientation " +
                                   std::to_string(design.final_orientation) + symmetric + " against the " +
                                   wall_name(last.wall) + " wall's tail",
           heading);
  Svg_text_style note{"note", s.font * 0.85};
  title_y -= s.font * 1.4;
  std::string widths = "belt width " + length_text(width) +
                       (layout.belt_width_given                               ? " (given)"
                        : width > 3 * diameter * 1.05 ? " (widened to fit the design)"
                                                      : " (about 3 part diameters)") +
                       ", part diameter " + length_text(diameter) + ", tail radius " + length_text(last.tail_radius) +
                       ", part units; y = 0 at the entering centre of mass; to scale, seen from above";
  svg.text({title_x, title_y}, widths, note);
  if (!layout.fits) {
    Svg_text_style warning = note;
    warning.fill = c.warning;
    warning.bold = true;
    title_y -= s.font * 1.2;
    svg.text({title_x, title_y},
             "warning: the belt is too narrow for this design: parts may miss fences or jam at the far wall" +
                 (layout.narrowest_fitting_belt > 0 ? "; it needs about " + length_text(layout.narrowest_fitting_belt)
                                                    : std::string()),
             warning);
  }

  draw_push_function_panel(svg, push, design, width + right_label_width + s.font * 6.5, y1, s, c);
  return svg.document(s.unit * 0.3, 1400);
}

}  // namespace partfeed
