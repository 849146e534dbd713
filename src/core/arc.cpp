#include "partfeed/arc.h"

#include <utility>

namespace partfeed {

Arc::Arc(Direction begin, Direction end, Ends ends) : begin_(std::move(begin)), end_(std::move(end)), ends_(ends) {}

Arc Arc::full_circle(const Direction& start) { return Arc(start, start, Ends::closed_begin); }

bool Arc::is_full_circle() const { return ends_ == Ends::closed_begin && begin_ == end_; }

bool Arc::is_point() const { return ends_ == Ends::closed && begin_ == end_; }

bool Arc::contains(const Direction& theta) const {
  if (theta == begin_) return ends_ != Ends::open;
  if (theta == end_) return ends_ == Ends::closed;
  if (begin_ == end_) return ends_ != Ends::closed;  // whole circle (minus the end point)
  return Direction::is_strictly_between(begin_, theta, end_);
}

double Arc::width_degrees() const {
  if (begin_ == end_) return ends_ == Ends::closed ? 0.0 : 360.0;
  double width = end_.degrees() - begin_.degrees();
  if (width <= 0) width += 360.0;
  return width;
}

}  // namespace partfeed
