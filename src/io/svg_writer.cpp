#include "partfeed/svg_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace partfeed {

namespace {

constexpr double pi = 3.14159265358979323846;

std::string escaped(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // XML 1.0 has no place for most control characters, even escaped.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') {
          out += ' ';
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::size_t code_points(const std::string& utf8) {
  std::size_t n = 0;
  for (char c : utf8)
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++n;
  return n;
}

// `value` with `decimals` decimals, trailing zeros dropped ("-0" becomes "0").
std::string compact_decimal(double value, int decimals) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string s = buffer;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

// Opacity is a fraction, not a length: printed at the coordinate resolution
// (whole units for parts measured in mm) 0.35 would become 0.
constexpr int opacity_decimals = 2;

Svg_point on_circle(Svg_point center, double radius, double degrees) {
  const double a = degrees * pi / 180.0;
  return {center.x + radius * std::cos(a), center.y + radius * std::sin(a)};
}

}  // namespace

Svg_path& Svg_path::move_to(Svg_point p) {
  commands_.push_back({'M', p, 0, false});
  extent_.push_back(p);
  current_ = p;
  has_current_ = true;
  return *this;
}

Svg_path& Svg_path::line_to(Svg_point p) {
  if (!has_current_) return move_to(p);
  commands_.push_back({'L', p, 0, false});
  extent_.push_back(p);
  current_ = p;
  return *this;
}

Svg_path& Svg_path::arc_to(Svg_point center, double end_angle_degrees, bool counter_clockwise) {
  if (!has_current_) throw std::logic_error("Svg_path::arc_to without a current point");
  const double radius = std::hypot(current_.x - center.x, current_.y - center.y);
  const double start = std::atan2(current_.y - center.y, current_.x - center.x) * 180.0 / pi;
  double sweep = counter_clockwise ? end_angle_degrees - start : start - end_angle_degrees;
  sweep = std::fmod(sweep, 360.0);
  if (sweep < 0) sweep += 360.0;
  if (radius == 0 || sweep < 1e-9) return *this;
  // Pieces of at most 90 degrees: SVG's end-point arcs are ill-conditioned
  // near 180 degrees, and each piece's extremes bound it.
  const int pieces = static_cast<int>(std::ceil(sweep / 90.0));
  const double sign = counter_clockwise ? 1.0 : -1.0;
  for (int k = 1; k <= pieces; ++k) {
    const double angle = start + sign * sweep * k / pieces;
    const Svg_point to = on_circle(center, radius, angle);
    commands_.push_back({'A', to, radius, counter_clockwise});
    for (int s = 1; s <= 8; ++s) extent_.push_back(on_circle(center, radius, start + sign * sweep * (k - 1 + s / 8.0) / pieces));
    current_ = to;
  }
  return *this;
}

Svg_path& Svg_path::close() {
  commands_.push_back({'Z', current_, 0, false});
  return *this;
}

Svg_writer::Svg_writer(double resolution) {
  if (!(resolution > 0) || !std::isfinite(resolution)) throw std::invalid_argument("Svg_writer: resolution must be positive");
  // (Up to 45 places: drawings take parts down to 1e-30 across, whose
  // coordinates 12 places printed as 0.)
  decimals_ = std::clamp(static_cast<int>(std::ceil(-std::log10(resolution) - 1e-9)), 0, 45);
}

void Svg_writer::set_title(const std::string& title) { title_ = title; }

std::string Svg_writer::number(double value) const {
  if (!std::isfinite(value)) throw std::invalid_argument("Svg_writer: a coordinate is not finite");
  return compact_decimal(value, decimals_);
}

std::string Svg_writer::point(Svg_point p) const { return number(p.x) + "," + number(-p.y); }

void Svg_writer::include(Svg_point p, double grow) {
  if (!has_bounds_) {
    low_ = high_ = p;
    has_bounds_ = true;
  }
  low_.x = std::min(low_.x, p.x - grow);
  low_.y = std::min(low_.y, p.y - grow);
  high_.x = std::max(high_.x, p.x + grow);
  high_.y = std::max(high_.y, p.y + grow);
}

std::string Svg_writer::style_attributes(const Svg_style& style) const {
  std::string a;
  if (!style.css_class.empty()) a += " class=\"" + escaped(style.css_class) + "\"";
  a += " fill=\"" + escaped(style.fill) + "\"";
  a += " stroke=\"" + escaped(style.stroke) + "\"";
  if (style.stroke != "none") a += " stroke-width=\"" + number(style.stroke_width) + "\"";
  if (style.opacity != 1) {
    if (!std::isfinite(style.opacity)) throw std::invalid_argument("Svg_writer: an opacity is not finite");
    a += " opacity=\"" + compact_decimal(style.opacity, opacity_decimals) + "\"";
  }
  if (!style.dash.empty()) {
    a += " stroke-dasharray=\"";
    for (std::size_t i = 0; i < style.dash.size(); ++i) a += (i ? " " : "") + number(style.dash[i]);
    a += "\"";
  }
  return a;
}

void Svg_writer::begin_group(const std::string& css_class, const std::string& id) {
  body_ += "<g";
  if (!css_class.empty()) body_ += " class=\"" + escaped(css_class) + "\"";
  if (!id.empty()) body_ += " id=\"" + escaped(id) + "\"";
  body_ += ">\n";
  ++depth_;
}

void Svg_writer::end_group() {
  if (depth_ == 0) throw std::logic_error("Svg_writer::end_group without begin_group");
  body_ += "</g>\n";
  --depth_;
}

void Svg_writer::line(Svg_point a, Svg_point b, const Svg_style& style) {
  body_ += "<line" + style_attributes(style) + " x1=\"" + number(a.x) + "\" y1=\"" + number(-a.y) + "\" x2=\"" +
           number(b.x) + "\" y2=\"" + number(-b.y) + "\"/>\n";
  include(a, style.stroke_width / 2);
  include(b, style.stroke_width / 2);
}

std::string Svg_writer::point_list(const std::vector<Svg_point>& points, double margin) {
  std::string list;
  std::string previous;
  for (const Svg_point& p : points) {
    // Points that print alike add bytes and nothing else.
    std::string text = point(p);
    if (text == previous) continue;
    list += (list.empty() ? "" : " ") + text;
    previous = std::move(text);
    include(p, margin);
  }
  return list;
}

void Svg_writer::polyline(const std::vector<Svg_point>& points, const Svg_style& style) {
  if (points.empty()) return;
  body_ += "<polyline" + style_attributes(style) + " points=\"" + point_list(points, style.stroke_width / 2) + "\"/>\n";
}

void Svg_writer::polygon(const std::vector<Svg_point>& points, const Svg_style& style) {
  if (points.empty()) return;
  body_ += "<polygon" + style_attributes(style) + " points=\"" + point_list(points, style.stroke_width / 2) + "\"/>\n";
}

void Svg_writer::path(const Svg_path& path, const Svg_style& style) {
  if (path.commands_.empty()) return;
  std::string d;
  for (const auto& c : path.commands_) {
    if (!d.empty()) d += ' ';
    switch (c.op) {
      case 'M':
      case 'L':
        d += c.op + point(c.to);
        break;
      case 'A':
        // y is flipped, so a counter-clockwise turn in the model is SVG's
        // negative-angle direction: sweep-flag 0.
        d += "A" + number(c.radius) + " " + number(c.radius) + " 0 0 " + (c.counter_clockwise ? "0 " : "1 ") + point(c.to);
        break;
      default:
        d += "Z";
    }
  }
  body_ += "<path" + style_attributes(style) + " d=\"" + d + "\"/>\n";
  for (const Svg_point& p : path.extent_) include(p, style.stroke_width / 2);
}

void Svg_writer::circle(Svg_point center, double radius, const Svg_style& style) {
  body_ += "<circle" + style_attributes(style) + " cx=\"" + number(center.x) + "\" cy=\"" + number(-center.y) + "\" r=\"" +
           number(radius) + "\"/>\n";
  include(center, radius + style.stroke_width / 2);
}

void Svg_writer::text(Svg_point at, const std::string& text, const Svg_text_style& style) {
  std::string a;
  if (!style.css_class.empty()) a += " class=\"" + escaped(style.css_class) + "\"";
  a += " x=\"" + number(at.x) + "\" y=\"" + number(-at.y) + "\" font-size=\"" + number(style.size) + "\"";
  if (style.fill != "black") a += " fill=\"" + escaped(style.fill) + "\"";
  if (style.anchor == Svg_anchor::middle) a += " text-anchor=\"middle\"";
  if (style.anchor == Svg_anchor::end) a += " text-anchor=\"end\"";
  if (style.bold) a += " font-weight=\"bold\"";
  if (style.rotation_degrees != 0)
    a += " transform=\"rotate(" + number(-style.rotation_degrees) + " " + number(at.x) + " " + number(-at.y) + ")\"";
  body_ += "<text" + a + ">" + escaped(text) + "</text>\n";

  // Estimated extent: sans-serif glyphs average about 0.55 em.
  const double width = 0.55 * style.size * static_cast<double>(code_points(text));
  const double left = style.anchor == Svg_anchor::start ? 0 : style.anchor == Svg_anchor::middle ? -width / 2 : -width;
  const double a_rad = style.rotation_degrees * pi / 180.0;
  const double c = std::cos(a_rad), s = std::sin(a_rad);
  for (double u : {left, left + width})
    for (double v : {-0.25 * style.size, 0.8 * style.size}) include({at.x + u * c - v * s, at.y + u * s + v * c});
}

std::string Svg_writer::document(double margin, double width_pixels, const std::string& background) const {
  if (depth_ != 0) throw std::logic_error("Svg_writer::document with a group still open");
  const Svg_point low = has_bounds_ ? Svg_point{low_.x - margin, low_.y - margin} : Svg_point{0, 0};
  const Svg_point high = has_bounds_ ? Svg_point{high_.x + margin, high_.y + margin} : Svg_point{1, 1};
  const double w = high.x - low.x, h = high.y - low.y;
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" + number(low.x) + " " + number(-high.y) + " " +
                    number(w) + " " + number(h) + "\"";
  if (width_pixels > 0) {
    char size[96];
    std::snprintf(size, sizeof size, " width=\"%.0f\" height=\"%.0f\"", width_pixels, width_pixels * h / w);
    out += size;
  }
  out += " font-family=\"sans-serif\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
  if (!title_.empty()) out += "<title>" + escaped(title_) + "</title>\n";
  if (!background.empty())
    out += "<rect x=\"" + number(low.x) + "\" y=\"" + number(-high.y) + "\" width=\"" + number(w) + "\" height=\"" +
           number(h) + "\" fill=\"" + escaped(background) + "\"/>\n";
  out += body_;
  out += "</svg>\n";
  return out;
}

}  // namespace partfeed
