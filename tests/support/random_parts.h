#pragma once
// Seeded, reproducible random parts for property tests.
//
// Every generator takes a `Rng&` (std::mt19937_64, seeded explicitly by the
// caller, never from std::random_device) and derives all values from its raw
// 64-bit draws with the integer helpers below, so that a seed gives the same
// part on every platform and standard library (std::uniform_*_distribution
// are implementation-defined; libm's sin and cos are not used for anything
// exact). Coordinates are exact rationals: integers on a grid, rationals with
// small denominators, or 6-decimal numbers.
//
// Outlines are returned counter-clockwise unless a comment says otherwise;
// they are simple polygons with at least three vertices and positive area.
// None of these helpers calls the library: they use their own exact hull and
// angle comparison, so that they can be used to check it.

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "partfeed/rational.h"

namespace partfeed::test {

using Rng = std::mt19937_64;

// ---- Random numbers from raw draws (platform independent) -------------------

// Uniform integer in [0, n), n > 0 (rejection sampling on raw draws).
std::uint64_t uniform_below(Rng& rng, std::uint64_t n);
// Uniform integer in [lo, hi], lo <= hi.
std::int64_t uniform_int(Rng& rng, std::int64_t lo, std::int64_t hi);
// Uniform double in [0, 1): 53 raw bits times 2^-53, exactly reproducible.
double uniform_unit(Rng& rng);
// True with probability numerator / denominator.
bool bernoulli(Rng& rng, std::uint64_t numerator, std::uint64_t denominator);

// ---- Exact geometry helpers ---------------------------------------------------

// The canonical rational numerator / denominator (denominator != 0). Use it
// instead of mpq_class(n, d), which does not canonicalize.
Rational ratio(std::int64_t numerator, std::int64_t denominator);

// Cross product (b - a) x (c - a): > 0 when a, b, c turn counter-clockwise.
Rational orientation(const Rational_point& a, const Rational_point& b, const Rational_point& c);
// Exact comparison of the angles of two non-zero vectors in [0, 360):
// negative, zero or positive like strcmp.
int compare_angles(const Rational_point& a, const Rational_point& b);
// The strictly convex hull (collinear and repeated points dropped),
// counter-clockwise from the lowest (then leftmost) point. Own monotone chain,
// independent of partfeed::convex_hull.
std::vector<Rational_point> simple_convex_hull(std::vector<Rational_point> points);
// Twice the signed area (positive for counter-clockwise outlines).
Rational twice_signed_area(const std::vector<Rational_point>& outline);

// An exact point on the unit circle, (cos a, sin a) with
// a = 90 * quadrant + 2 atan(p / q), p uniform in [0, q) (so a is spread over
// the quadrant, slightly denser near its middle). quadrant in 0..3.
Rational_point unit_circle_point(Rng& rng, int quadrant, std::uint32_t q = 1u << 16);
// Same, uniform quadrant.
Rational_point random_unit_circle_point(Rng& rng, std::uint32_t q = 1u << 16);
// p rotated about the origin by the angle of `unit` (an exact unit vector).
Rational_point rotate(const Rational_point& p, const Rational_point& unit);
// Nearest integer (halves away from zero).
Rational round_to_integer(const Rational& value);

// ---- Part generators -------------------------------------------------------

// Coordinates of generated vertices: integers, or exact rationals with
// moderate denominators (points exactly on an ellipse or a ray).
enum class Grid { integer, rational };

// (a) A random strictly convex polygon with 3..max_vertices vertices
// (max_vertices >= 3), of size about `scale` (coordinates up to a few times
// `scale`). Either points exactly on a random rotated ellipse or points at
// random radii in random directions, then their convex hull.
std::vector<Rational_point> random_convex_polygon(Rng& rng, std::size_t max_vertices, Grid grid = Grid::integer,
                                                  std::int64_t scale = 1'000'000);

// (b) A random simple polygon star-shaped about the origin (the origin is
// strictly inside its kernel): `vertices` (>= 4) distinct directions, sorted,
// at random radii in [scale / 10, scale]. Not convex in general.
std::vector<Rational_point> random_star_polygon(Rng& rng, std::size_t vertices, Grid grid = Grid::integer,
                                                std::int64_t scale = 1'000'000);

// (c) A comb with 2..max_teeth teeth (max_teeth >= 2) separated by deep
// notches, sometimes with a handle (a fork); randomly rotated (exactly, by a
// rational rotation, or by a multiple of 90 degrees) and translated.
std::vector<Rational_point> random_comb_polygon(Rng& rng, std::size_t max_teeth);

// (d) The regular n-gon (n >= 3) centred at the origin, vertex k at angle
// phase_degrees + 360 k / n and distance `radius`, with every coordinate
// rounded to 6 decimals as CAD files store them (computed in 320-bit floating
// point, so the rounding is the correctly rounded one on every platform).
std::vector<Rational_point> regular_polygon_6dp(int n, const Rational& radius, const Rational& phase_degrees = 0);

// ---- Centers of mass ---------------------------------------------------------

// A random point strictly inside the convex hull of `points` (which must not
// be all collinear): a convex combination of the hull's vertices with
// positive integer weights of random magnitudes (up to 2^max_weight_bits), so
// that it sometimes lies close to a vertex or an edge.
Rational_point random_point_inside_hull(Rng& rng, const std::vector<Rational_point>& points,
                                        int max_weight_bits = 12);

// ---- Point sets (for hull tests) ------------------------------------------

// n random points with coordinates in [-range, range], with many repeated
// and collinear points when range is small; sometimes all on one line.
std::vector<Rational_point> random_point_set(Rng& rng, std::size_t n, std::int64_t range);

}  // namespace partfeed::test
