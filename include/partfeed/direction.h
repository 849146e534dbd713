#pragma once
// Exact angles. A Direction is the angle of a non-zero vector with rational
// coordinates; angles add by complex multiplication and compare by orientation
// predicates, so no decision ever rounds. Backed by CGAL's exact kernel.

#include <cstddef>
#include <string>

#include "partfeed/rational.h"
#include "partfeed/export.h"

namespace partfeed {

class PARTFEED_API Direction {
 public:
  // The angle 0 (the +x axis).
  Direction();
  // The angle of the vector (x, y). Throws std::invalid_argument for (0, 0).
  Direction(const Rational& x, const Rational& y);

  // An exact direction within `max_error_degrees` of `degrees` (a rational
  // number of degrees, any value, read exactly and reduced mod 360).
  // Multiples of 90 degrees are exact. Throws std::invalid_argument unless
  // max_error_degrees >= 1e-12 (NaN included).
  static Direction from_degrees(const Rational& degrees, double max_error_degrees = 1e-12);
  // Same, from a double, taken at its exact binary value (for values that are
  // not user input, such as plots). Throws std::invalid_argument also for a
  // non-finite `degrees`.
  static Direction from_degrees(double degrees, double max_error_degrees = 1e-12);

  // Copies share one reference-counted exact vector; moves and destruction
  // never throw.

  Direction(const Direction&);
  Direction(Direction&&) noexcept;
  Direction& operator=(const Direction&);
  Direction& operator=(Direction&&) noexcept;
  ~Direction();

  // The primitive integer vector along this direction (coprime coordinates),
  // the same for every vector of the same angle.
  Rational x() const;
  Rational y() const;

  // Angle in [0, 360) degrees, and in [0, 2 pi) radians, rounded to double
  // (for reports and plots; decisions use the exact operators below).
  double degrees() const;
  double radians() const;

  // Exact angle arithmetic (complex multiplication); none of it throws but
  // std::bad_alloc.
  Direction operator+(const Direction& other) const;  // angle sum
  Direction operator-(const Direction& other) const;  // angle difference
  Direction operator-() const;                        // the negated angle
  Direction opposite() const;                         // plus 180 degrees
  Direction quarter_turn() const;                     // plus 90 degrees

  // Angles are ordered by their value in [0, 360): 359 degrees is greater than
  // 1 degree, and theta and theta + 180 compare correctly.
  friend PARTFEED_API bool operator==(const Direction& a, const Direction& b);
  friend bool operator!=(const Direction& a, const Direction& b) { return !(a == b); }
  friend PARTFEED_API bool operator<(const Direction& a, const Direction& b);
  friend bool operator>(const Direction& a, const Direction& b) { return b < a; }
  friend bool operator<=(const Direction& a, const Direction& b) { return !(b < a); }
  friend bool operator>=(const Direction& a, const Direction& b) { return !(a < b); }

  // True when going counter-clockwise from `from`, `x` comes strictly before `to`
  // and strictly after `from` (x lies in the open arc (from, to)). When from ==
  // to the open arc is the whole circle minus that point.
  static bool is_strictly_between(const Direction& from, const Direction& x, const Direction& to);

  // "(x, y)" with exact rational coordinates, for messages and JSON.
  std::string exact_string() const;

  // Implementation detail: storage for the CGAL handle (one pointer).
  struct Access;

 private:
  alignas(void*) unsigned char storage_[sizeof(void*)];
  friend struct Access;
};

}  // namespace partfeed
