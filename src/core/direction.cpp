#include "partfeed/direction.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <stdexcept>
#include <utility>

#include "core/exact_kernel.h"

namespace partfeed {

using exact::Kernel_direction;

struct Direction::Access {
  static Kernel_direction& get(Direction& d) { return *std::launder(reinterpret_cast<Kernel_direction*>(d.storage_)); }
  static const Kernel_direction& get(const Direction& d) {
    return *std::launder(reinterpret_cast<const Kernel_direction*>(d.storage_));
  }
  static void construct(Direction& d, Kernel_direction value) { new (d.storage_) Kernel_direction(std::move(value)); }
};

static_assert(sizeof(Kernel_direction) <= sizeof(void*), "Direction's storage holds one CGAL handle");
static_assert(alignof(Kernel_direction) <= alignof(void*), "Direction's storage alignment");

namespace exact {

Rational to_rational(const FT& value) { return Rational(CGAL::exact(value)); }

Rational_point to_rational_point(const Point& p) { return {to_rational(p.x()), to_rational(p.y())}; }

const Kernel_direction& kernel_direction(const Direction& d) { return Direction::Access::get(d); }

Direction make_direction(const Kernel_direction& d) { return Direction(to_rational(d.dx()), to_rational(d.dy())); }

Direction make_direction(const Vector& v) { return make_direction(Kernel_direction(v)); }

}  // namespace exact

namespace {

Kernel_direction rotated(const Kernel_direction& a, const exact::FT& cx, const exact::FT& cy) {
  // (a.dx + i a.dy)(cx + i cy): angles add under complex multiplication.
  return Kernel_direction(a.dx() * cx - a.dy() * cy, a.dx() * cy + a.dy() * cx);
}

}  // namespace

Direction::Direction() { Access::construct(*this, Kernel_direction(1, 0)); }

Direction::Direction(const Rational& x, const Rational& y) {
  if (sgn(x) == 0 && sgn(y) == 0) throw std::invalid_argument("a direction needs a non-zero vector");
  Access::construct(*this, Kernel_direction(exact::to_ft(x), exact::to_ft(y)));
}

Direction::Direction(const Direction& other) { Access::construct(*this, Access::get(other)); }
Direction::Direction(Direction&& other) noexcept { Access::construct(*this, Access::get(other)); }
Direction& Direction::operator=(const Direction& other) {
  Access::get(*this) = Access::get(other);
  return *this;
}
Direction& Direction::operator=(Direction&& other) noexcept {
  Access::get(*this) = Access::get(other);
  return *this;
}
Direction::~Direction() { Access::get(*this).~Kernel_direction(); }

Direction Direction::from_degrees(const Rational& degrees, double max_error_degrees) {
  if (!(max_error_degrees >= 1e-12)) throw std::invalid_argument("from_degrees: error bound below 1e-12 degrees");
  // Reduce exactly to [0, 360) so that multiples of 90 degrees come out exact.
  const mpz_class turns(Rational(degrees / 360));  // truncates toward zero
  Rational reduced = degrees - Rational(turns) * 360;
  if (sgn(reduced) < 0) reduced += 360;
  // No shared static directions: CGAL handles are not shared across threads.
  static const int quarter[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  for (int q = 0; q < 4; ++q)
    if (reduced == 90 * q) return Direction(quarter[q][0], quarter[q][1]);
  // cos and sin rounded to 2^-50: the vector's angle is off by at most about
  // 2^-50 radians from the rounding plus a few ulps from the double
  // evaluation of the reduced value, far below 1e-12 degrees.
  const double radians = reduced.get_d() * (M_PI / 180.0);
  const double scale = std::ldexp(1.0, 50);
  mpz_class x(std::nearbyint(std::cos(radians) * scale));
  mpz_class y(std::nearbyint(std::sin(radians) * scale));
  return Direction(Rational(x), Rational(y));
}

Direction Direction::from_degrees(double degrees, double max_error_degrees) {
  if (!std::isfinite(degrees)) throw std::invalid_argument("from_degrees: angle is not finite");
  return from_degrees(Rational(degrees), max_error_degrees);
}

namespace {

// The primitive integer vector along (x, y): coprime integers, so that a
// direction built by arithmetic prints as simply as it can.
std::pair<Rational, Rational> primitive(const Rational& x, const Rational& y) {
  mpz_class denominator_lcm;
  mpz_lcm(denominator_lcm.get_mpz_t(), x.get_den_mpz_t(), y.get_den_mpz_t());
  mpz_class ix = x.get_num() * (denominator_lcm / x.get_den());
  mpz_class iy = y.get_num() * (denominator_lcm / y.get_den());
  mpz_class divisor;
  mpz_gcd(divisor.get_mpz_t(), ix.get_mpz_t(), iy.get_mpz_t());
  return {Rational(ix / divisor), Rational(iy / divisor)};
}

}  // namespace

Rational Direction::x() const {
  const auto& d = Access::get(*this);
  return primitive(exact::to_rational(d.dx()), exact::to_rational(d.dy())).first;
}
Rational Direction::y() const {
  const auto& d = Access::get(*this);
  return primitive(exact::to_rational(d.dx()), exact::to_rational(d.dy())).second;
}

double Direction::radians() const {
  const auto& d = Access::get(*this);
  // The kernel's interval approximation is tight for all but huge, tiny or
  // deeply computed coordinates; only those pay for exact evaluation.
  const auto ix = CGAL::to_interval(d.dx());
  const auto iy = CGAL::to_interval(d.dy());
  auto tight = [](const std::pair<double, double>& i) {
    return std::isfinite(i.first) && std::isfinite(i.second) &&
           i.second - i.first <= 1e-13 * std::max(std::abs(i.first), std::abs(i.second));
  };
  double angle;
  if (tight(ix) && tight(iy)) {
    angle = std::atan2(0.5 * (iy.first + iy.second), 0.5 * (ix.first + ix.second));
  } else {
    // Scale exactly before converting, so that huge or tiny rationals do not
    // overflow or underflow.
    const Rational x = exact::to_rational(d.dx()), y = exact::to_rational(d.dy());
    const Rational big = abs(x) > abs(y) ? Rational(abs(x)) : Rational(abs(y));
    angle = std::atan2(Rational(y / big).get_d(), Rational(x / big).get_d());
  }
  if (angle < 0) angle += 2 * M_PI;
  if (angle >= 2 * M_PI) angle = 0;
  return angle;
}

double Direction::degrees() const {
  double value = radians() * (180.0 / M_PI);
  return value >= 360.0 ? 0.0 : value;
}

Direction Direction::operator+(const Direction& other) const {
  const auto& b = Access::get(other);
  Direction result;
  Access::get(result) = rotated(Access::get(*this), b.dx(), b.dy());
  return result;
}

Direction Direction::operator-(const Direction& other) const {
  const auto& b = Access::get(other);
  Direction result;
  Access::get(result) = rotated(Access::get(*this), b.dx(), -b.dy());
  return result;
}

Direction Direction::operator-() const {
  const auto& a = Access::get(*this);
  Direction result;
  Access::get(result) = Kernel_direction(a.dx(), -a.dy());
  return result;
}

Direction Direction::opposite() const {
  Direction result;
  Access::get(result) = -Access::get(*this);
  return result;
}

Direction Direction::quarter_turn() const {
  const auto& a = Access::get(*this);
  Direction result;
  Access::get(result) = Kernel_direction(-a.dy(), a.dx());
  return result;
}

bool operator==(const Direction& a, const Direction& b) { return Direction::Access::get(a) == Direction::Access::get(b); }

bool operator<(const Direction& a, const Direction& b) { return Direction::Access::get(a) < Direction::Access::get(b); }

bool Direction::is_strictly_between(const Direction& from, const Direction& x, const Direction& to) {
  const auto& f = Access::get(from);
  const auto& d = Access::get(x);
  const auto& t = Access::get(to);
  if (d == f) return false;
  if (f == t) return true;  // the circle minus `from`
  // CGAL's counterclockwise_in_between tests d in the open arc (f, t).
  return d.counterclockwise_in_between(f, t);
}

std::string Direction::exact_string() const {
  const auto& d = Access::get(*this);
  const auto [x, y] = primitive(exact::to_rational(d.dx()), exact::to_rational(d.dy()));
  return "(" + x.get_str() + ", " + y.get_str() + ")";
}

}  // namespace partfeed
