#pragma once
// A tiny self-contained SVG writer for looking at results, after Clipper2's
// Utils/clipper.svg.h. Callers draw in model coordinates with +y up; the
// writer flips y into SVG's y-down frame, sizes the viewBox to what was drawn
// and prints numbers compactly (to a fixed resolution, no trailing zeros), so
// that a drawing of a part stays small and text stays upright. "Drawing
// units" are those model coordinates. Every number written must be finite:
// a drawing call given a non-finite coordinate, size, width or opacity throws
// std::invalid_argument (the bounding box may already have grown by the
// points before it; nothing is written). Otherwise the calls throw nothing but
// std::bad_alloc unless their comment says so.

#include <string>
#include <vector>
#include "partfeed/export.h"

namespace partfeed {

struct Svg_point {
  double x = 0;
  double y = 0;
};

struct Svg_style {
  std::string css_class;           // class attribute (empty: none)
  std::string stroke = "black";    // "none": no outline
  double stroke_width = 1;         // drawing units; grows the bounding box by half, even without a stroke
  std::string fill = "none";       // any SVG paint, written as given (escaped)
  double opacity = 1;              // 1: attribute left out; printed to 2 decimals
  std::vector<double> dash{};      // stroke-dasharray, drawing units; empty: solid
};

enum class Svg_anchor { start, middle, end };

struct Svg_text_style {
  std::string css_class;           // class attribute (empty: none)
  double size = 12;                // font size, drawing units
  std::string fill = "black";      // "black": attribute left out
  Svg_anchor anchor = Svg_anchor::start;
  bool bold = false;
  double rotation_degrees = 0;     // counter-clockwise about the anchor point
};

// A path of straight segments and circular arcs, built in model coordinates.
// Each call returns *this, for chaining; coordinates are not checked until
// Svg_writer::path writes them (and must be finite).
class PARTFEED_API Svg_path {
 public:
  Svg_path& move_to(Svg_point p);
  // A segment from the current point; without one, the same as move_to.
  Svg_path& line_to(Svg_point p);
  // A circular arc about `center` from the current point (which sets the
  // radius) to the point at `end_angle_degrees` (measured at `center`, from
  // +x), turning counter-clockwise or clockwise (model frame, +y up), by less
  // than a full turn: an end at the current point's angle, or a zero radius,
  // adds nothing. Throws std::logic_error without a current point.
  Svg_path& arc_to(Svg_point center, double end_angle_degrees, bool counter_clockwise);
  // Closes the subpath ("Z"). The current point stays at the last point, not
  // the subpath's start.
  Svg_path& close();

 private:
  friend class Svg_writer;
  struct Command {
    char op = 'M';  // M, L, A or Z
    Svg_point to;
    double radius = 0;
    bool counter_clockwise = false;
  };
  std::vector<Command> commands_;
  std::vector<Svg_point> extent_;  // points whose bounding box covers the path
  Svg_point current_;
  bool has_current_ = false;
};

class PARTFEED_API Svg_writer {
 public:
  // Numbers are printed with as many decimals as `resolution` (drawing units)
  // needs, and no more (0 to 45). Throws std::invalid_argument unless
  // resolution is finite and > 0.
  explicit Svg_writer(double resolution = 0.01);

  // <title> of the document, for viewers and screen readers (escaped; empty:
  // none).
  void set_title(const std::string& title);

  // Groups nest; every begin_group needs its end_group before document().
  // An empty class or id is left out. end_group throws std::logic_error when
  // no group is open.
  void begin_group(const std::string& css_class, const std::string& id = "");
  void end_group();

  // Shapes in model coordinates, growing the bounding box. polyline and
  // polygon draw nothing for no points and skip points that print alike.
  void line(Svg_point a, Svg_point b, const Svg_style& style);
  void polyline(const std::vector<Svg_point>& points, const Svg_style& style);
  void polygon(const std::vector<Svg_point>& points, const Svg_style& style);
  void path(const Svg_path& path, const Svg_style& style);
  void circle(Svg_point center, double radius, const Svg_style& style);
  // UTF-8 text at its anchor point (on the baseline); escaped for XML, control
  // characters other than tab and newline replaced by spaces.
  void text(Svg_point at, const std::string& text, const Svg_text_style& style);

  // Bounding box of everything drawn so far, model coordinates (text by an
  // estimate of its width). Meaningless while empty().
  bool empty() const { return !has_bounds_; }
  Svg_point lower_left() const { return low_; }
  Svg_point upper_right() const { return high_; }

  // The whole document, starting with "<svg": viewBox is the bounding box
  // grown by `margin` on every side, filled with `background` (empty: none),
  // `width_pixels` wide (0: no width and height attributes; the height
  // follows the aspect ratio). An empty writer gives the unit square at the
  // origin, without the margin. Throws std::logic_error when a group is
  // still open, std::invalid_argument for a non-finite margin. Can be called
  // again after more drawing.
  std::string document(double margin, double width_pixels = 0, const std::string& background = "white") const;

  // `value` as printed in the document ("-0" becomes "0"; y is not flipped).
  // Throws std::invalid_argument for a non-finite value.
  std::string number(double value) const;

 private:
  void include(Svg_point p, double grow = 0);
  std::string point(Svg_point p) const;
  // The points as "x,y x,y ...", skipping repeats, growing the bounds.
  std::string point_list(const std::vector<Svg_point>& points, double margin);
  std::string style_attributes(const Svg_style& style) const;

  int decimals_ = 2;
  std::string title_;
  std::string body_;
  int depth_ = 0;
  bool has_bounds_ = false;
  Svg_point low_;
  Svg_point high_;
};

}  // namespace partfeed
