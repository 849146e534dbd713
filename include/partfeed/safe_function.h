#pragma once
// The safe function F_safe of a part (seed 003, MODEL.md section 4): for each
// orientation alpha of the part on the track, the widest gap T(90 deg, g) it
// crosses without falling or toppling, under the seed's support-segment rule.
// By the guillotine principle the part in orientation alpha passes the trap
// T(phi, g) iff g <= F_safe(alpha + 90 deg - phi). F_safe has period 180 deg.
//
// Frames: alpha is the counter-clockwise rotation from the part frame (input
// coordinates, center of mass at the origin) to the track frame (travel
// toward +x, the wall on y = 0). Widths are in the part's input units.
//
// The combinatorial structure (the star hull's edges, the support cones) is
// exact; widths are evaluated in doubles on it, to about 1e-12 of the part's
// size, on long thin and near-degenerate parts too. Of 135,392 widths of 17
// families of a review's parts (needles of several shapes 10^2 to 10^10
// times as long as wide, gears whose radial edges lie exactly opposite,
// parts whose C lies 10^-3 to 10^-17 of their size from an edge's line,
// stars, combs, ellipses, symmetric parts), all but 10 lie within the
// brute-force sweep's bounds (which allow 1e-12 of the size for rounding).
// Those 10 lie where C is within 4e-17 of the size of an edge's line, where
// the sweep's own outline in doubles has C on that line: F_safe, continuous
// in C there, is up to 3e-9 of the size above it, as its square-root growth
// with C's distance from the line predicts. Trap design refuses parts
// beyond 10^6 times as long as wide, whose orientations its 1e-6 of the
// diameter for ties cannot tell apart.

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "partfeed/direction.h"
#include "partfeed/part.h"
#include "partfeed/export.h"

namespace partfeed {

// What limits the safe width at an orientation.
enum class Safe_bound_kind {
  fall_forward,    // the part tips forward into the gap: the rightmost vertex is too close ahead of C
  fall_backward,   // the part tips backward: the leftmost vertex is too close behind C
  topple,          // no support segment of one support cone spans the gap (its shortest chord along the track)
  topple_between,  // the chords that reach far enough behind C (one cone) do not reach far enough ahead (another)
};

// A support cone: the support segments whose end points lie on one pair of
// opposite star-hull edges. Edges are 0-based indices into Part::vertices()
// (edge i runs from vertex i to vertex i + 1; Part::input_indices() maps
// them to the input, which is how describe() names them); -1 when that side
// of C meets no boundary (C outside the part, in a notch).
struct Support_cone_edges {
  long ahead_edge = -1;   // the edge at the chord's end that points along +x
  long behind_edge = -1;  // the edge at its other end
};

struct Safe_bound {
  Safe_bound_kind kind = Safe_bound_kind::fall_forward;
  // fall_forward / fall_backward: 0-based index into Part::hull() (which
  // starts from the lowest point) of the frontmost (fall_forward) or
  // rearmost (fall_backward) hull vertex, along the track at that alpha.
  std::size_t hull_vertex = 0;
  // topple: the cone; topple_between: the cone reaching behind C (both edges -1 when the bound is set just
  // behind C, by the segments that reach behind C at all)
  Support_cone_edges cone;
  Support_cone_edges other_cone;   // topple_between: the cone reaching ahead of C
};

// The same edges, the same feature (every field equal: the fields a kind
// leaves unused keep the values an evaluation gives them).
inline bool operator==(const Support_cone_edges& a, const Support_cone_edges& b) {
  return a.ahead_edge == b.ahead_edge && a.behind_edge == b.behind_edge;
}
inline bool operator!=(const Support_cone_edges& a, const Support_cone_edges& b) { return !(a == b); }
inline bool operator==(const Safe_bound& a, const Safe_bound& b) {
  return a.kind == b.kind && a.hull_vertex == b.hull_vertex && a.cone == b.cone && a.other_cone == b.other_cone;
}
inline bool operator!=(const Safe_bound& a, const Safe_bound& b) { return !(a == b); }

struct Safe_value {
  double width = 0;  // F_safe, input units, >= 0
  Safe_bound bound;
};

// A maximal interval of orientations over which one feature bounds F_safe.
// Ends are located by bisection on the bounding feature to within
// `Safe_function::break_tolerance_degrees`, between samples
// `Safe_function::sample_step_degrees()` apart, and closer where F_safe is
// small against what it can change by between two of them (long thin parts
// near the orientations that stand them across the track; down to 1/256 of
// a step, where at most an eighth of the intervals need it): a piece
// narrower than that spacing can be missed by the walk (never by `at`,
// which evaluates directly).
struct Safe_piece {
  double begin_degrees = 0;  // alpha, within [0, 180]
  double end_degrees = 0;
  Safe_bound bound;
  // Where the piece begins exactly, when that is a rational direction: the
  // part falls over one hull vertex, then over the next, and the hull edge
  // between them stands perpendicular to the track there. Otherwise empty.
  std::optional<Direction> exact_begin;
};

class PARTFEED_API Safe_function {
 public:
  // Builds the star hull and its support cones, and lists for each arc of
  // 4 degrees of alpha the few cones that can bound F_safe there: O(n log n)
  // for parts whose rays from C cross the boundary a bounded number of
  // times. Copies what it needs from `part`. Throws nothing but
  // std::bad_alloc for any valid Part (std::logic_error only on an internal
  // inconsistency).
  explicit Safe_function(const Part& part);

  // F_safe at alpha (degrees, any finite value, taken mod 360) and what
  // bounds it: O(n log n) at worst, far less on most parts (4 us at 10^3
  // vertices and 37 us at 10^5 on the benchmark's stars, docs/PERFORMANCE.md).
  // Throws std::invalid_argument for a non-finite alpha; operator() likewise.
  Safe_value at(double alpha_degrees) const;
  // F_safe alone, the same value as at(alpha).width without naming the
  // bound (which costs a pass over the convex hull).
  double operator()(double alpha_degrees) const;

  // F_safe at k * sample_step_degrees() for k = 0 .. sample_count - 1, over
  // one period [0, 180) (computed once, on first use, by any thread).
  static constexpr std::size_t sample_count = 720;
  static constexpr double sample_step_degrees() { return 180.0 / sample_count; }
  const std::vector<double>& samples() const;
  // The pieces over [0, 180), in order (computed once, on first use).
  const std::vector<Safe_piece>& pieces() const;
  static constexpr double break_tolerance_degrees = 1e-7;

  // Number of star-hull pieces and support cones (for reports and benchmarks).
  std::size_t star_hull_size() const;
  std::size_t support_cone_count() const;
  // The star hull's boundary, counter-clockwise, part frame (C at the origin),
  // input units, in doubles (for drawings).
  std::vector<std::array<double, 2>> star_hull_outline() const;

  // A sentence naming the feature, e.g. "falls forward: hull vertex 3
  // (1000, 0) is the part's front" (hull vertices as in Part::hull(), edges
  // by their input vertices, e.g. "edge 4-5"; coordinates are input ones).
  // Precondition: `bound` came from this Safe_function (its indices are not
  // checked).
  std::string describe(const Safe_bound& bound) const;

  struct Impl;

 private:
  // Shared and immutable once built (the lazy tables are guarded inside), so
  // copies are cheap and a Safe_function may be read from several threads.
  std::shared_ptr<Impl> impl_;
};

}  // namespace partfeed
