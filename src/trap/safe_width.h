#pragma once
// The safe width at one orientation: the widest gap T(90 deg, g) that the
// part, turned by alpha, crosses without falling or toppling under the seed's
// support-segment rule (MODEL.md section 4), evaluated on the support cones.
//
// With the gap's rear edge x behind C, a placement is safe iff some support
// segment reaches at least x behind C and at least g - x ahead of it. Write
// L and R for those two reaches of a segment (measured along the track) and
// h(x) = max { R : L >= x } (0 when no segment reaches x). Every placement is
// safe iff g <= x + h(x) for all x in [0, g], so
//     F_safe(alpha) = inf over x >= 0 of (x + h(x)).
// On one cone both reaches move monotonically with the chord's direction; in
// (1/L, 1/R) the cone is a straight segment, so R = x / (p x - k) along it,
// and the infimum lies at a jump of h, at a crossing of two cones, or where
// one cone's horizontal length is least: each is a closed-form candidate.

#include <cstddef>
#include <vector>

#include "trap/support_cones.h"

namespace partfeed::trap_detail {

enum class Bound_kind {
  fall_forward,    // C passes the gap's rear edge before the part reaches across: x = 0
  fall_backward,   // nothing reaches far enough behind C: h = 0
  topple,          // the shortest chord (along the track) of one support cone
  topple_between,  // one cone's rear reach against another cone's front reach
};

struct Safe_width {
  double width = 0;
  Bound_kind kind = Bound_kind::fall_forward;
  std::size_t behind_cone = 0;  // the cone whose rear reach sets x (fall_forward: unused)
  std::size_t ahead_cone = 0;   // the cone whose front reach sets h(x) (fall_backward: unused)
};

// The ways an evaluation avoids the chords that cannot set h; none changes
// a value (tests turn them off to check that).
struct Evaluation_shortcuts {
  bool skip_far_cones = true;         // cones turned too far from the track's direction
  bool skip_outreached_cones = true;  // cones (and runs of them) that a chord already found reaches beyond
  bool drop_dominated = true;         // chords another reaches beyond both ways, before the sort
  bool list_per_arc = true;           // only the cones listed for the arc of orientations (where listed)
};

// The track orientations alpha within `half_width` of `middle` (radians; one
// orientation where half_width is 0), and bounds that hold over all of them
// on the cosine of the angle between a chord and the track's direction
// (turning the track by t turns every chord relative to it by t).
class Orientation_range {
 public:
  Orientation_range(double middle, double half_width);

  double middle() const { return middle_; }
  double cos_middle() const { return cos_middle_; }
  double sin_middle() const { return sin_middle_; }
  // At least the cosine of every chord direction of `cone` over the range
  // (1 where one of them can lie along the track).
  double largest_cosine(const Support_cone& cone) const;
  // At most the cosine of the chord direction `direction` (part frame) over
  // the range.
  double least_cosine(const Support_cone::Unit& direction) const;
  // At every orientation of the range, an evaluation sees among `cone`'s
  // chords one that reaches at least this far behind C and ahead of it
  // (0 both ways where the cone's end chords can turn away from the track).
  struct Reaches {
    double behind = 0, ahead = 0;
  };
  Reaches least_reaches(const Support_cone& cone) const;

 private:
  Support_cone::Unit turned(const Support_cone::Unit& direction) const;  // into the track frame at the middle

  double middle_, cos_middle_, sin_middle_, cos_delta_, sin_delta_;
};

// The support cones, as support_cones() makes them (in order of direction,
// one full turn), with the bounds that let an evaluation pass over most of
// them: the farthest end of any cone (what a cone far from the track's
// direction can reach) and, per run of consecutive cones, the farthest ends
// ahead and behind. And, per arc of orientations (4 degrees of alpha), the
// few cones that can set h anywhere on it: an evaluation then adds those
// and walks over none. Arcs where more than `longest_list` cones can are
// walked instead (on smooth convex parts most chords near the track's
// direction reach about as far, and an arc's list would hold thousands).
struct Cone_index {
  struct Run {
    std::size_t first = 0, last = 0;  // cones first..last
    double ahead = 0, behind = 0;     // the farthest ahead and behind end of their chords
    bool narrow = false;              // spans less than a quarter turn
  };
  static constexpr std::size_t run_length = 32;
  // Arc a holds alpha in [-pi + a arc_width, -pi + (a + 1) arc_width].
  struct Arc {
    std::size_t first = 0, last = 0;  // its cones are arc_cones[first .. last)
    bool listed = false;
  };
  static constexpr std::size_t arc_count = 90;
  static constexpr double arc_width = 2 * 3.14159265358979323846264338327950 / arc_count;
  static constexpr std::size_t longest_list = 256;
  static Orientation_range arc_orientations(std::size_t arc);

  Cone_index() = default;
  explicit Cone_index(std::vector<Support_cone> cones);

  std::vector<Support_cone> cones;
  double farthest = 0;
  std::vector<Run> runs;  // runs[k] holds cones k * run_length ...
  std::vector<Arc> arcs;  // none when there are no cones
  std::vector<std::size_t> arc_cones;
};

// alpha in radians (any finite value): the rotation from the part frame to
// the track frame.
Safe_width safe_width(const Cone_index& index, double alpha, const Evaluation_shortcuts& shortcuts = {});

}  // namespace partfeed::trap_detail
