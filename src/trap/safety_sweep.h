#pragma once
// Independent brute-force checker for the safety of parts crossing guillotine
// traps (MODEL.md section 4, seed 003). Written from MODEL.md and the seed only:
// it does not use the fast algorithm (envelopes, support cones) of src/trap/,
// nor CGAL or any exact kernel. Plain doubles.
//
// Frames (MODEL.md sections 1, 2, 4). An Outline is in the part frame: the
// center of mass C at the origin. Orientation alpha turns the part frame into
// the track frame counter-clockwise: world point = R(alpha) * p + position.
// Parts travel toward +x; angles are counter-clockwise from +x.
//
// Gap trap T(90 deg, g): the track is missing between x = a and x = a + g. A
// placement is described by t = C_x - a; C is over the gap for 0 < t < g (the
// end placements t = 0 and t = g are tested as gap placements too; that
// changes nothing, the safe sets are closed). The widest safe gap F(alpha) is
// the largest g such that every placement with t in [0, g] is safe.
//
// Safety rules (Safety_rule):
// - support_segment (the seed's): the placement is safe iff some support
//   segment S(beta) -- the chord of the star hull through C in direction beta,
//   between the farthest boundary points of P on the two rays from C (an end
//   is C itself where its ray misses P) -- has one end point with x <= a and
//   the other with x >= a + g.
// - physical: safe iff C lies in the convex hull of
//   (P n {x <= a}) u (P n {x >= a + g}); C on the hull boundary counts as safe.
// Every support-safe placement is physically safe, so F_support <= F_physical.
//
// ---- How sweep_safe_width bounds F(alpha) --------------------------------------
//
// Both rules reduce to one formula. Let D be the set of pairs (t, s) such that
// the placement with the near cut line t behind C and the far cut line s ahead
// of C (s = g - t) is safe. D is a down-set (shrinking t or s only adds track
// under the part), and
//     F = inf over x > 0 of ( x + M(x) ),  M(x) = sup{ s : (t, s) in D, t >= x }
// (M = 0 where that set is empty). Proof: g is safe iff every t in (0, g) has
// (t, g - t) in D iff g <= t + M(t) for all t in (0, g); and t + M(t) >= t, so
// a t with t + M(t) < g automatically lies in (0, g). For a finite set of pairs
// (widest_gap_of_pairs) the infimum is taken just right of each distinct t
// value: F = min( t_max, min_k ( t_(k-1) + max{s : t >= t_k} ) ), t_0 = 0.
// A subset of D gives a lower bound, a set of pairs that dominates every point
// of D (coordinate-wise) gives an upper bound.
//
// support_segment: a support segment in direction beta (cos beta >= 0) has
// L = rho(beta + pi) cos beta (its end behind C, measured along x) and
// R = rho(beta) cos beta (its end ahead), rho = distance from C to the farthest
// boundary point on the ray (see "Radial function" below). D is the
// down-closure of these pairs. Sampled lines through C, fixed in the part
// frame (so one table serves every alpha and both ends of each segment):
// `directions` evenly spaced lines per half turn (part-frame angles
// k pi / directions) plus the line through every vertex other than C itself,
// so that no vertex direction lies strictly between two consecutive lines.
// Between two consecutive lines both rays stay on the same edges (the
// crossing order along a ray can only change at a vertex), so each end point
// moves monotonically along its edge and L and R are monotone; at a sampled
// vertex direction the farthest point is the larger of the two one-sided
// limits (the radial function is upper semicontinuous). Where the vertical
// (cos beta = 0) lies between two consecutive lines, both ends run
// monotonically to x = 0 there, so the pairs in between are dominated by the
// two samples.
//   lower = formula on the sampled pairs (each is a true support segment);
//   upper = formula on the corners (max L, max R) of consecutive samples,
//           which dominate every support segment between them.
// physical: S(t) = sup{ s : (t, s) in D } is non-increasing. t is sampled at
// `placements` + 1 evenly spaced values in [0, L_max] (L_max = extent of P
// behind C) plus t = -x_v for every vertex behind C; at each, S(t) is bracketed
// by bisection on s (to 1e-10 of the part's size), [s_lo, s_hi] (where the
// previous t's bracket is still valid -- its s_lo still safe -- it is kept).
//   lower = formula on the pairs (t_k, s_lo(t_k));
//   upper = formula on the pairs (t_k, s_hi(t_(k-1))), since S(t) <= S(t_(k-1))
//           on (t_(k-1), t_k] and nothing is safe for t > L_max.
//
// Guarantees: lower <= F(alpha) <= upper for the exact polygon, up to
// floating-point rounding and the tolerances below (both negligible unless the
// outline has features below about 1e-9 of its size); the bounds are widened
// by 1e-12 of the part's size for that rounding. They are NOT approximate
// because of sampling: sampling only makes them wider. Typical widths at the
// default resolution: support rule a few 1e-3 of the part's size where F is
// limited by a tilted support segment (the corners overshoot by one direction
// step), 0 where F is the part's extent or set by a vertex direction; physical
// rule about L_max / placements.
// Tolerances: evenly spaced lines closer than 1e-9 rad to a vertex line are
// dropped; C within 1e-12 of the part's size from a clipped point counts as
// inside the hull; elevation sums within 1e-12 rad of 0 count as C on the hull.
//
// ---- Radial function (Sweep_model, built once per outline) -------------------
//
// Sort the distinct vertex directions seen from C (every vertex but C itself);
// inside each open angular sector between consecutive ones, the set of edges
// crossed by the ray is fixed and so is their order along it (edges of a
// simple polygon do not cross), so the farthest boundary point lies on one
// edge, found for all sectors at once by a segment tree over the sectors into
// which every edge is inserted along its angular span (one comparison per
// tree node, O(n log n) however much the spans overlap). A ray in a sector is
// then cast against that one edge; a ray on a vertex direction takes the
// farthest of the vertices on it and the two adjacent sectors' edges (radial
// edges, along a ray, are caught by their end vertices). This is exact up to
// rounding, without an edge-parameter tolerance.
//
// Physical rule, per orientation (frame of the cut normal m): the vertices
// sorted along m with prefix / suffix extremes of their elevations seen from
// C, and the highest and lowest boundary point on any line <p, m> = const (the
// topmost / bottommost edge per slab between consecutive vertex abscissae, by
// the same segment tree); C is in the hull of (P n {x <= -t}) u (P n {x >= s})
// iff both are non-empty and the extreme elevations of the two sides (those
// vertices and the two cut lines' highest and lowest points) sum to >= 0 for
// the highest and <= 0 for the lowest. sweep_passes_trap knows its cut lines
// in advance (2 N + 2 abscissae along m): each vertex is filed under the
// nearest cut on its side and each edge inserted into a segment tree over the
// cuts it spans, without sorting the vertices.
//
// Cost, n vertices, D = directions, N = placements:
//   Sweep_model construction: O(n log n + D) (sort of the vertex directions,
//     the segment tree, then D + n sampled lines by merging sorted runs and
//     monotone cursors).
//   safe_width, support_segment: O(D + n) pairs; dominated pairs are dropped
//     in O(D + n) (bucketed by L) before the survivors are sorted.
//   safe_width, physical: O(n log n) for the profile, then (N + n) values of t,
//     each O(log n) per test (about 3 tests when the previous bracket holds,
//     ~35 bisection steps otherwise).
//   passes_trap, support_segment: O((D + n + N) log(D + n + N)) (the N + 1
//     evenly spaced and up to D + n critical placements, sorted; where all
//     are safe, the pieces' filter in O(D + n) and about 150 evaluations of
//     the radial function per searched piece, few or none), plus
//     O(log n) per bisection step in pairs of samples whose corner is active
//     (a scan of the D + n corners at each placement that needs one).
//   passes_trap, physical: O(n log N + N), and where every evenly spaced
//     placement is safe, O(n log n) more for the placements between them.
//   passes_trap, either rule, first compares the width with the part's extents ahead of and behind C along
//     m, O(n): wider than one, the part falls at the first or the last placement (C on the near cut line
//     with no point beyond the far one, or the reverse), and the answer is false. (Physical rule: the
//     whole test's own comparison, to the bit. Support rule: no segment's computed reach exceeds the
//     extent, or 0 where the extent is negative, by more than rounding, measured below 1e-15 of the
//     part's size; the test leaves the tolerance plus 1e-11. That holds while the sweep's own cross
//     products stay finite, coordinates below about 1e154; beyond, the whole test errs too.)
//   passes_trap, either rule, then screens every 25th evenly spaced placement (the same values, tested the
//     same way, without the sort and without bisection): an unsafe one there is the answer, false, in
//     O(D + n) (support) or O(n) (physical); only a part that the screen finds safe everywhere (or in need
//     of bisection) pays for the whole test. The verdicts are the whole test's.
// The free functions keep the last Sweep_model built on the calling thread
// and reuse it while the outline (compared vertex by vertex, O(n)) and the
// resolution are unchanged; code that checks one outline many times can hold
// its own Sweep_model instead.
//
// ---- sweep_passes_trap ------------------------------------------------------
//
// A direct test, without the guillotine principle: the cut lies between the
// lines <p, m> = 0 and <p, m> = width, m = (sin phi, -cos phi) the unit normal
// that increases along +x. The part rests against the outer wall (C_y = -min
// y of the rotated outline; y does not matter for safety) and steps along +x
// so that <C, m> runs over `placements` + 1 evenly spaced values from 0 to
// width (both ends exactly: C on either cut line). Each placement is tested
// directly with the general normal m of the track frame, turned back into the
// part frame (<R(alpha) p, m> = <p, R(-alpha) m>), not through the guillotine
// principle:
// - support_segment: the support segments' end points are measured along m;
//   the sampled lines above and, where a pair of consecutive samples could
//   hide an active segment (its corner is active), bisected until one is found
//   or the interval is below 1e-11 rad: exact per placement up to that
//   resolution. Besides the evenly spaced placements, C is also placed just
//   beyond (1e-9 of the part's size) 0 and the behind-end L of every sampled
//   line, 0 < <C, m> < width: the unsafe placements form intervals that start
//   just beyond 0 or a value where M(t) = sup{R : L >= t} drops, which is the
//   L of a sample (L and R are monotone between samples), and such an
//   interval can be as short as width - F, far below one step. The upper
//   bound's formula takes its infimum just beyond such a level too, and its
//   corners dominate every segment, so at phi = 90 deg the answer is false
//   for every width > upper of safe_width (and true for every width <= lower),
//   up to that 1e-9 and rounding, at any `placements`.
//   An unsafe interval can also start where M is continuous: there
//   t + M(t) falls through the width along the piece of segments (between
//   two consecutive samples) that holds the staircase, so L + R equals the
//   width there and falls as L grows. On such a piece L and R move
//   oppositely and L + R (each end's reach along m is a + b tan(beta - c)) is
//   convex or concave in tan(beta - c), with one critical point at most: a
//   golden-section search finds it, and bisection (to 1e-14 rad) each root
//   of L + R = width beside it. Where all the placements above are safe, C
//   is also placed past every root where L + R falls as L grows, at offsets
//   growing fourfold from the 1e-9 above up to the width (the interval can
//   be deep only some way past its start, where L + R is nearly flat or
//   where the next piece takes over), and at the piece's least L + R. Only
//   pieces that could hold the staircase below the width are searched:
//   min L + min R below it, max L + max R not, and min L plus the samples'
//   largest R at L >= max L below it (at a line through a vertex the
//   piece's own end is its one-sided limit, not the sample).
//   With these the answer is the exact one up to the tolerances above, not
//   to the sampling. Without them a fuzzed needle, 1.18e8 long, passed a
//   cut 1.7e-4 wider than its F (a tenth of one evenly spaced step), and a
//   pentagon whose F is set where two pieces cross passed one 5e-4 wider. A
//   review's 11,930 random cases (stars, needles, slivers, spiky stars,
//   combs, V shapes; random cut angles) had cuts up to 2e-4 of the part's
//   size too wide pass; with these placements, on those and 17,880 more,
//   and on 38,770 cases of a second review (C in a notch or a hair inside
//   the hull, many vertices on one ray, scales 1e+-100 and 1e+-144, up to
//   4,000 vertices, cut angles near 0.15 and pi - 0.15 rad, vertex
//   directions and edges along or across the cut normal), no cut wider
//   than F by more than 1e-9 of the part's size (the offset past each L)
//   plus its 1e-12 tolerance passes, and only slivers and needles fail a
//   cut narrower than F, by at most 3e-9 of the size (the bisection's
//   floor of 1e-11 rad).
// - physical: the hull test of the physical rule above with the cut lines
//   <p, m> = 0 and <p, m> = width (C-relative: x = -<C, m> and x = width -
//   <C, m> along m), from the profile along m.
// physical: where the evenly spaced placements are all safe, the test is
//   also made where it is least safe between them. Between two placements
//   at which a cut line meets a vertex, each line crosses one slab of the
//   profile, and C is in the hull iff the sides' highest slopes seen from C
//   sum to at least 0 and their lowest to at most 0 (each the larger of
//   the side's vertices' and the cut point's, which is y0 / t + k along
//   the slab's top edge): that sum is least at an end (tested a hair
//   inside, and at the vertex placements themselves), where the larger
//   changes hands, or at the one least of the two cut points' slopes
//   together. So a failure confined to a stretch of travel shorter than a
//   step is found too: a review's thin V was unsafe over about 1e-7 of
//   travel at a width 5.5e-4 above the threshold, and 400 and 400 * 24,000
//   evenly spaced placements alike passed it.

#include <array>
#include <cstddef>
#include <vector>

namespace partfeed::trap_check {

// A part outline in the part frame: counter-clockwise simple polygon, the center of mass at the origin.
// (Either orientation is accepted; at least three vertices, finite coordinates.)
struct Outline {
  std::vector<std::array<double, 2>> vertices;
};

enum class Safety_rule { support_segment, physical };

// directions: evenly spaced support lines per half turn, in the part frame (the lines through the vertices
// are added).
// placements: evenly spaced placements across the cut (sweep_passes_trap) or values of t
// behind C (sweep_safe_width, physical rule).
struct Sweep_resolution {
  int directions = 1440;
  int placements = 400;
};

// Bounds on the widest gap (trap T(90 deg, g)) that the part, rotated by alpha (radians, counter-clockwise,
// part frame -> track frame), crosses safely under `rule`: lower <= true value <= upper (see above).
struct Width_bounds {
  double lower;
  double upper;
};

// The ways passes_trap settles a verdict before its whole test; none changes one (tests turn them off to
// check that).
struct Sweep_shortcuts {
  bool extents_first = true;  // a part too short along the cut normal for the width falls at once
};

// A reusable checker for one outline: the radial function and the sampled lines (part frame) are built
// once; every query below reuses them. The queries are const and thread-safe. Throws std::invalid_argument
// on a bad outline (fewer than 3 vertices, non-finite or all at the origin) or resolution (directions < 4,
// placements < 2, or above 10^7).
class Sweep_model {
 public:
  explicit Sweep_model(const Outline&, const Sweep_resolution& = {}, const Sweep_shortcuts& = {});

  // Bounds on the widest safe gap at orientation alpha (see above); throws for a non-finite alpha.
  Width_bounds safe_width(double alpha_radians, Safety_rule) const;

  // The direct test of sweep_passes_trap (see above and there).
  bool passes_trap(double alpha_radians, double phi_radians, double width, Safety_rule) const;

  // Whether the part is shorter along the cut normal than `width` > 0, ahead of C or behind it (to within
  // the rule's rounding room, see "Cost"): passes_trap is then false at once. No argument checks.
  bool shorter_than_cut(double alpha_radians, double phi_radians, double width, Safety_rule) const;

  // Distance from C to the farthest boundary point of P on the ray from C in part-frame direction theta,
  // 0 where the ray meets P nowhere (at a vertex direction: the larger one-sided limit).
  double reach(double theta_radians) const;

  // Number of sampled lines (evenly spaced plus vertex lines).
  std::size_t sampled_lines() const;

 private:
  struct Line {
    double psi;                 // part-frame angle of the line's forward direction u, in [0, pi]
    std::array<double, 2> u;    // unit vector
    double ahead, behind;       // reach along u and along -u
    // Their limits as psi approaches the line from below and from above: the reaches themselves, except
    // on a vertex direction, where the reach is the larger of the two.
    std::array<double, 2> ahead_limits{}, behind_limits{};
  };
  // The limits of the reach on the ray theta (direction u) from below and from above, `reach` off a vertex
  // direction.
  std::array<double, 2> one_sided_reaches(double theta, const std::array<double, 2>& u, double reach) const;
  double sector_reach(int sector, const std::array<double, 2>& u) const;
  double reach_at(double theta, const std::array<double, 2>& u) const;
  double reach_from(double theta, const std::array<double, 2>& u, std::size_t& cursor) const;  // ascending theta
  void frame_pairs(const std::array<double, 2>& m, std::vector<std::array<double, 2>>& samples,
                   std::vector<std::array<double, 2>>& corners) const;
  bool shorter_than_cut(const std::array<double, 2>& m, double width, Safety_rule) const;
  // (L, R) of the support segment on the line at part-frame angle psi, measured along m.
  std::array<double, 2> segment_pair(double psi, const std::array<double, 2>& m) const;
  // passes_trap's placements past the crossings of L + R with the width between samples (see the .cpp).
  std::vector<double> crossing_placements(const std::array<double, 2>& m,
                                          const std::vector<std::array<double, 2>>& samples,
                                          const std::vector<std::array<double, 2>>& corners, double width,
                                          double tolerance) const;

  std::vector<std::array<double, 2>> vertices_;
  Sweep_resolution resolution_;
  Sweep_shortcuts shortcuts_;
  double scale_ = 0.0;                         // largest distance of a vertex from C
  std::vector<double> angles_;                 // distinct vertex directions, ascending in (-pi, pi]
  std::vector<std::array<double, 2>> units_;   // their unit vectors
  std::vector<double> vertex_reach_;           // reach on each vertex direction
  std::vector<int> sector_edge_;               // farthest edge in sector (angles_[i], angles_[i + 1]), -1: none
  std::vector<Line> lines_;                    // sampled lines, by psi
};

// Throws std::invalid_argument on a bad outline (fewer than 3 vertices, non-finite or all at the
// origin) or resolution (directions < 4, placements < 2, or above 10^7). Uses the thread's cached Sweep_model
// (see "Cost" above).
Width_bounds sweep_safe_width(const Outline&, double alpha_radians, Safety_rule, const Sweep_resolution& = {});

// Direct test in the track frame of MODEL.md section 4 (no guillotine principle): the part rotated by alpha
// travels along +x across the cut between two parallel lines at angle phi (radians, in (0, pi)) with the
// travel direction, perpendicular distance `width` apart; returns true if every sampled placement along the
// way is safe under `rule`. width = 0 is no cut (true). Throws std::invalid_argument for phi outside
// (0, pi), a negative or non-finite width, or a bad outline or resolution. Uses the thread's cached
// Sweep_model.
bool sweep_passes_trap(const Outline&, double alpha_radians, double phi_radians, double width, Safety_rule,
                       const Sweep_resolution& = {});

// ---- Helpers -----------------------------------------------------------------

// The widest safe gap of the down-closure of a finite set of pairs (L, R), L, R >= 0 (negative values are
// treated as 0): inf over x > 0 of ( x + max{R : L >= x} ), the max taken as 0 over an empty set.
double widest_gap_of_pairs(std::vector<std::array<double, 2>> pairs);

// An Outline from points in any frame: translated so that `center_of_mass` is the origin, consecutive
// repeated points dropped, and made counter-clockwise.
Outline make_outline(const std::vector<std::array<double, 2>>& points, std::array<double, 2> center_of_mass);

// The area centroid of a simple polygon (shoelace formula), in the points' frame.
std::array<double, 2> area_centroid(const std::vector<std::array<double, 2>>& points);

}  // namespace partfeed::trap_check
