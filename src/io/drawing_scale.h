#pragma once
// Sizes of a drawing's text and lines, in drawing units, tied to one length
// (about a part diameter) so that a drawing looks the same whatever the
// part's units.

namespace partfeed {
namespace io {

struct Drawing_scale {
  explicit Drawing_scale(double unit_length) : unit(unit_length), font(0.11 * unit_length), line(0.006 * unit_length) {}

  double unit;  // about a part diameter
  double font;  // font size of ordinary labels
  double line;  // width of a thin line
};

}  // namespace io
}  // namespace partfeed
