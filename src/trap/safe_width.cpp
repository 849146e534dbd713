#include "trap/safe_width.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "trap/angular_intervals.h"

namespace partfeed::trap_detail {

namespace {

constexpr std::size_t none = static_cast<std::size_t>(-1);
constexpr double pi = 3.14159265358979323846264338327950;
constexpr double two_pi = 2 * pi;
// Below this, a reach changes too little along its cone to tell a curve from
// its corner; the corner (both largest reaches) then stands for the cone.
constexpr double flat_slope = 1e-12;

// A cone whose two reaches grow and shrink together: its corner (largest L,
// largest R) dominates all its chords.
struct Corner {
  double behind = 0;  // L
  double ahead = 0;   // R
  std::size_t cone = 0;
};

// A cone whose front reach shrinks as its rear reach grows: R = x / (p x - k)
// for x = L in [low, high], k > 0, p = 1 / Ra + k / La (through its low end).
// Evaluated from that end, x / (x / Ra + k (x - La) / La), whose terms are
// never negative: where C lies very near an edge's line, p and k are huge,
// and p x - k, their difference, lost every digit (a triangle with C 1e-33
// above its base got F_safe 0.16 of its size too wide).
struct Curve {
  double low = 0, ahead_at_low = 0;  // (La, Ra), both > 0
  double high = 0;                   // Lb
  double k = 0;
  double inverse_ahead_at_low = 0, k_over_low = 0;  // 1 / Ra, k / La
  double p = 0;                                     // their sum
  std::size_t cone = 0;
  bool saturated = false;  // the sweep is past its low end
  bool growing = false;    // it entered the sweep undominated

  double ahead_at(double x) const { return x / (x * inverse_ahead_at_low + k_over_low * std::max(0.0, x - low)); }
};

struct Reaches {
  std::vector<Corner> corners;
  std::vector<Curve> curves;
};

// The chords of `cone` turned by the rotation (cos alpha, sin alpha) whose
// front end points along +x: the cone's directions are narrower than a half
// turn, so it meets the half-turn window (-90, 90) degrees in one interval,
// clipped where it enters or leaves (there both reaches are 0).
void add_chords(const Support_cone& cone, std::size_t index, double cos_alpha, double sin_alpha, Reaches& out) {
  const double begin_x = cos_alpha * cone.begin_direction.x - sin_alpha * cone.begin_direction.y;
  const double end_x = cos_alpha * cone.end_direction.x - sin_alpha * cone.end_direction.y;
  if (!(begin_x > 0) && !(end_x > 0)) return;
  const double ahead_low = begin_x > 0 ? cone.ahead_at_begin * begin_x : 0;
  const double ahead_high = end_x > 0 ? cone.ahead_at_end * end_x : 0;
  const double behind_low = begin_x > 0 ? cone.behind_at_begin * begin_x : 0;
  const double behind_high = end_x > 0 ? cone.behind_at_end * end_x : 0;
  if (cone.ahead.edge != no_edge && cone.behind.edge != no_edge) {
    // With t = tan(gamma): R = d1 / (A1 + B1 t) and L = d2 / (A2 + B2 t),
    // (A, B) the edges' normals turned by alpha; without t, R = x / (p x - k)
    // with k = -B1 d2 / (B2 d1), and p through the low end.
    const Support_cone::Unit& n1 = cone.ahead_normal;
    const Support_cone::Unit& n2 = cone.behind_normal;
    const double b1 = sin_alpha * n1.x + cos_alpha * n1.y;
    const double b2 = -(sin_alpha * n2.x + cos_alpha * n2.y);
    const double d1 = cone.ahead.distance, d2 = cone.behind.distance;
    if (b1 * b2 < 0 && std::fabs(b1) > flat_slope && std::fabs(b2) > flat_slope) {
      Curve curve;
      curve.k = -b1 * d2 / (b2 * d1);
      curve.cone = index;
      const bool rising = behind_high > behind_low;
      curve.low = rising ? behind_low : behind_high;
      curve.high = rising ? behind_high : behind_low;
      curve.ahead_at_low = rising ? ahead_low : ahead_high;
      if (curve.high > curve.low && curve.low > 0 && curve.ahead_at_low > 0) {
        curve.inverse_ahead_at_low = 1 / curve.ahead_at_low;
        curve.k_over_low = curve.k / curve.low;
        curve.p = curve.inverse_ahead_at_low + curve.k_over_low;
        out.curves.push_back(curve);
        return;
      }
    }
  }
  out.corners.push_back({std::max(behind_low, behind_high), std::max(ahead_low, ahead_high), index});
}

// The chords found so far that no other found reaches beyond both ways, in
// order of rear reach (so in reverse order of front reach): a staircase.
class Staircase {
 public:
  void clear() { steps_.clear(); }

  // Whether a chord found reaches strictly farther than (behind, ahead) both
  // ways. Of the steps beyond `behind`, the first reaches farthest ahead.
  // The step that answered last is tried first: neighbouring cones are
  // mostly outreached by the same chord.
  bool outreaches(double behind, double ahead) const {
    if (last_ < steps_.size() && steps_[last_].behind > behind && steps_[last_].ahead > ahead) return true;
    const auto beyond = std::upper_bound(steps_.begin(), steps_.end(), behind,
                                         [](double b, const Step& step) { return b < step.behind; });
    if (beyond == steps_.end() || !(beyond->ahead > ahead)) return false;
    last_ = static_cast<std::size_t>(beyond - steps_.begin());
    return true;
  }

  void add(double behind, double ahead) {
    auto at = std::lower_bound(steps_.begin(), steps_.end(), behind,
                               [](const Step& step, double b) { return step.behind < b; });
    if (at != steps_.end() && at->ahead >= ahead) return;  // reached already
    if (at != steps_.end() && at->behind == behind) at = steps_.erase(at);
    auto first = at;  // the steps just before that it reaches beyond
    while (first != steps_.begin() && std::prev(first)->ahead <= ahead) --first;
    at = steps_.erase(first, at);
    steps_.insert(at, {behind, ahead});
  }

 private:
  struct Step {
    double behind, ahead;
  };
  std::vector<Step> steps_;  // behind ascending, ahead descending
  mutable std::size_t last_ = 0;
};

// The farthest ends of a cone's chords ahead of and behind C (the distance
// along an edge's line is convex in the angle: its largest is at an end).
double farthest_ahead(const Support_cone& cone) { return std::max(cone.ahead_at_begin, cone.ahead_at_end); }
double farthest_behind(const Support_cone& cone) { return std::max(cone.behind_at_begin, cone.behind_at_end); }

// Bounds on chords compared with the staircase are widened by this (relative)
// so that rounding in a cosine never lets them pass for outreached.
constexpr double bound_room = 1 + 1e-12;

// Whether a chord in `staircase` reaches beyond every chord whose ends lie
// at most (behind, ahead) from C and whose direction's cosine with the
// track's is at most `bound`: one cone (its farthest ends) or a run of them.
bool outreaches_all(const Staircase& staircase, double behind, double ahead, double bound) {
  return staircase.outreaches(behind * bound * bound_room, ahead * bound * bound_room);
}
bool outreaches_cone(const Staircase& staircase, const Support_cone& cone, double bound) {
  return outreaches_all(staircase, farthest_behind(cone), farthest_ahead(cone), bound);
}

// A cone found for an arc's list, with its bound on the cosine over the arc.
struct Listed_cone {
  std::size_t cone;
  double bound;
};

// Walks out from the cone on the track's direction (at the range's middle)
// both ways and calls add(k) on every cone k whose chords can set h somewhere
// in `range`: those whose chords can reach as far, both ways, as the level
// (a chord of the cone on the track's direction reaches that far: their
// farthest end times the range's bound on the cosine of their direction
// with the track's) and, with `skip_outreached`, that no chord in
// `staircase` (which add grows) reaches beyond both ways. Each way, the walk
// stops at the first cone whose bound times the part's farthest reach falls
// short of the level: the directions of every cone beyond it, up to where
// the other way stopped, lie farther from the track's than that cone's or
// the other stopping cone's, so they fall short too. On most parts that is
// well before the half turn. A run of cones not yet walked over is passed
// over as a whole where a chord found reaches farther both ways than the
// run's farthest ends times the run's bound. The walk starts where the
// chords are longest, so most runs go that way. It ends early where add
// returns false.
template <class Add>
void walk_out(const Cone_index& index, const Orientation_range& range, bool skip_outreached, const Staircase& staircase,
              Add add) {
  const auto& cones = index.cones;
  const std::size_t count = cones.size();
  const double farthest = index.farthest;
  const std::size_t axis = interval_at(cones, -range.middle());
  const Orientation_range::Reaches on_axis = range.least_reaches(cones[axis]);
  const double level = std::min(on_axis.behind, on_axis.ahead);
  // Whether the walk goes on to a cone whose bound is `bound`.
  auto goes_on = [&](double bound) { return bound > 0 && farthest * bound >= level; };
  bool stopped = false;
  // Whether the walk goes on to cone k (with that bound); adds its chords
  // when they can matter.
  auto visit = [&](std::size_t k, double bound) {
    if (!goes_on(bound)) return false;
    const Support_cone& cone = cones[k];
    if (cone.farthest * bound >= level && !(skip_outreached && outreaches_cone(staircase, cone, bound)))
      stopped = !add(k);
    return !stopped;
  };
  // The run that cone k begins (walking ahead) or ends (walking back), if
  // it is narrow enough for the cosine to fall throughout it and holds
  // `unwalked` cones or fewer; else null.
  auto run_from = [&](std::size_t k, bool ahead, std::size_t unwalked) -> const Cone_index::Run* {
    const Cone_index::Run& run = index.runs[k / Cone_index::run_length];
    if ((ahead ? run.first : run.last) != k || !run.narrow || run.last - run.first + 1 > unwalked) return nullptr;
    return &run;
  };
  // Whether the walk passes over that run as a whole (where it would go on
  // to the cone with bound `bound`). The run's bound is the larger of its
  // first and last cones': narrower than a quarter turn (plus the range) and
  // not holding the track's direction, the run's directions have their
  // largest cosine at one of its ends, or are within the half width of the
  // track's direction at one of them. (Not its first cone's alone: with the
  // range's width, a walk can pass the half turn, where the cosine rises.)
  auto passes_over = [&](const Cone_index::Run* run, double bound) {
    if (!run || !goes_on(bound)) return false;
    const double run_bound = std::max(range.largest_cosine(cones[run->first]), range.largest_cosine(cones[run->last]));
    return skip_outreached && outreaches_all(staircase, run->behind, run->ahead, run_bound);
  };
  if (!add(axis)) return;
  std::size_t ahead_steps = 1;
  for (; ahead_steps < count; ++ahead_steps) {
    const std::size_t k = (axis + ahead_steps) % count;
    const double bound = range.largest_cosine(cones[k]);
    const Cone_index::Run* run = run_from(k, true, count - ahead_steps);
    if (passes_over(run, bound)) {
      ahead_steps += run->last - run->first;
      continue;
    }
    if (!visit(k, bound)) break;
  }
  if (stopped) return;
  for (std::size_t step = 1; step + ahead_steps < count; ++step) {
    const std::size_t k = (axis + count - step) % count;
    const double bound = range.largest_cosine(cones[k]);
    const Cone_index::Run* run = run_from(k, false, count - ahead_steps - step);
    if (passes_over(run, bound)) {
      step += run->last - run->first;
      continue;
    }
    if (!visit(k, bound)) break;
  }
}

// The arc of track orientations that holds alpha (in [-pi, pi]).
std::size_t arc_at(double alpha) {
  const double position = (alpha + pi) / Cone_index::arc_width;
  return position > 0 ? std::min(Cone_index::arc_count - 1, static_cast<std::size_t>(position)) : std::size_t{0};
}

// The chords of the cones that can matter at alpha: of those listed for its
// arc where there is a list, else of those the walk finds, the ones that the
// chords found before them do not outreach.
void reaches_at(const Cone_index& index, double alpha, const Evaluation_shortcuts& shortcuts, Staircase& staircase,
                Reaches& out) {
  out.corners.clear();
  out.curves.clear();
  const auto& cones = index.cones;
  const Orientation_range orientation(alpha, 0);
  const double cos_alpha = orientation.cos_middle(), sin_alpha = orientation.sin_middle();
  if (!shortcuts.skip_far_cones) {
    for (std::size_t k = 0; k < cones.size(); ++k) add_chords(cones[k], k, cos_alpha, sin_alpha, out);
    return;
  }
  staircase.clear();
  const auto add = [&](std::size_t k) {
    const std::size_t corners = out.corners.size(), curves = out.curves.size();
    add_chords(cones[k], k, cos_alpha, sin_alpha, out);
    if (!shortcuts.skip_outreached_cones) return true;
    for (std::size_t i = corners; i < out.corners.size(); ++i) staircase.add(out.corners[i].behind, out.corners[i].ahead);
    // (A curve enters by its low end only, the chord drop_dominated trusts
    // too: along it the sweep evaluates R = x / (p x - k), whose rounding
    // at the high end can exceed that of the products.)
    for (std::size_t i = curves; i < out.curves.size(); ++i) staircase.add(out.curves[i].low, out.curves[i].ahead_at_low);
    return true;
  };
  if (shortcuts.list_per_arc && !index.arcs.empty()) {
    const Cone_index::Arc& arc = index.arcs[arc_at(alpha)];
    if (arc.listed) {
      // (The list holds the cones that reach farthest first, so that the
      // staircase soon outreaches most of the others.)
      for (std::size_t i = arc.first; i < arc.last; ++i) {
        const std::size_t k = index.arc_cones[i];
        const Support_cone& cone = cones[k];
        const double bound = orientation.largest_cosine(cone);
        if (bound > 0 && !(shortcuts.skip_outreached_cones && outreaches_cone(staircase, cone, bound))) add(k);
      }
      return;
    }
  }
  walk_out(index, orientation, shortcuts.skip_outreached_cones, staircase, add);
}

// Lists the cones whose chords can set h anywhere on the arc: the walk over
// its orientations, with a staircase of each found cone's least reaches over
// the arc (a chord every evaluation there sees at least that long); then
// those that the whole staircase outreaches are dropped. A cone left out is
// outreached, at every orientation of the arc, by a chord that the
// evaluation sees (from a cone listed, or from one itself outreached), so it
// never sets h there. Leaves the arc unlisted where more than
// `longest_list` cones are left.
void list_cones(Cone_index& index, std::size_t arc_index, Staircase& staircase, std::vector<Listed_cone>& found) {
  const auto& cones = index.cones;
  // (A walk that finds this many, before the staircase drops most, is
  // seldom worth listing and would make the build slow.)
  constexpr std::size_t longest_walk = 4 * Cone_index::longest_list;
  Cone_index::Arc& arc = index.arcs[arc_index];
  arc.first = arc.last = index.arc_cones.size();
  const Orientation_range range = Cone_index::arc_orientations(arc_index);
  staircase.clear();
  found.clear();
  const auto add = [&](std::size_t k) {
    const Support_cone& cone = cones[k];
    found.push_back({k, range.largest_cosine(cone)});
    const Orientation_range::Reaches least = range.least_reaches(cone);
    if (least.behind > 0 && least.ahead > 0) staircase.add(least.behind, least.ahead);
    return found.size() <= longest_walk;
  };
  walk_out(index, range, true, staircase, add);
  if (found.size() > longest_walk) return;
  found.erase(std::remove_if(found.begin(), found.end(),
                             [&](const Listed_cone& listed) {
                               return outreaches_cone(staircase, cones[listed.cone], listed.bound);
                             }),
              found.end());
  if (found.size() > Cone_index::longest_list) return;
  // Farthest-reaching both ways first (in index order among equals).
  const auto reach = [&](const Listed_cone& listed) {
    const Support_cone& cone = cones[listed.cone];
    return std::min(farthest_behind(cone), farthest_ahead(cone)) * listed.bound;
  };
  std::sort(found.begin(), found.end(), [&](const Listed_cone& a, const Listed_cone& b) {
    const double ra = reach(a), rb = reach(b);
    return ra != rb ? ra > rb : a.cone < b.cone;
  });
  for (const Listed_cone& listed : found) index.arc_cones.push_back(listed.cone);
  arc.listed = true;
  arc.last = index.arc_cones.size();
}

// A chord that another reaches farther behind C than and at least as far
// ahead of C as never sets h: every x it reaches, the other reaches too.
// Such chords are most of them on most parts, so they are dropped here, in
// linear time, before the sweep's sort: in buckets of rear reach, a cone's
// chords go when a chord of a strictly higher bucket reaches as far ahead as
// any of them (a curve reaches farthest ahead at its low end). Bucket order
// implies strict order of rear reach, since rounding a product is monotone.
void drop_dominated(Reaches& reaches, std::vector<double>& beyond) {
  auto& corners = reaches.corners;
  auto& curves = reaches.curves;
  const std::size_t count = corners.size() + curves.size();
  if (count < 2) return;
  double longest = 0;
  for (const auto& c : corners) longest = std::max(longest, c.behind);
  for (const auto& c : curves) longest = std::max(longest, c.high);
  if (!(longest > 0)) return;
  const double scale = static_cast<double>(count) / longest;
  // (A rear reach can come out a little below 0 where a cone's chord ends
  // on an edge seen almost edge-on: the lowest bucket.)
  auto bucket = [&](double behind) {
    const double position = behind * scale;
    return position > 0 ? std::min(count - 1, static_cast<std::size_t>(position)) : std::size_t{0};
  };
  // beyond[b]: the farthest front reach of a chord in a bucket above b.
  beyond.assign(count, 0.0);
  auto note = [&](double behind, double ahead) {
    const std::size_t b = bucket(behind);
    if (b > 0) beyond[b - 1] = std::max(beyond[b - 1], ahead);
  };
  for (const auto& c : corners) note(c.behind, c.ahead);
  for (const auto& c : curves) note(c.low, c.ahead_at_low);
  for (std::size_t b = count - 1; b-- > 0;) beyond[b] = std::max(beyond[b], beyond[b + 1]);
  auto dominated = [&](double behind, double ahead) {
    const double other = beyond[bucket(behind)];
    return other > 0 && ahead <= other;
  };
  corners.erase(std::remove_if(corners.begin(), corners.end(), [&](const Corner& c) { return dominated(c.behind, c.ahead); }),
                corners.end());
  curves.erase(std::remove_if(curves.begin(), curves.end(), [&](const Curve& c) { return dominated(c.high, c.ahead_at_low); }),
               curves.end());
}

// The sweep's events: every rear reach at which a chord enters or a curve
// saturates (and x = 0, which closes the sweep).
enum class Event_kind { corner, curve_entry, curve_saturation, origin };
struct Event {
  double x;
  Event_kind kind;
  std::size_t index;
};

struct Workspace {
  Staircase staircase;
  Reaches reaches;
  std::vector<double> beyond;
  std::vector<Event> events;
  std::vector<std::size_t> growing;
};

// Keeps the smallest candidate. Candidates within rounding of the best (ties,
// as on centrally symmetric parts, where falling forward and backward come
// together) keep the first offered, so that the bounding feature does not
// flicker between orientations.
struct Best {
  Safe_width result;
  void offer(double width, Bound_kind kind, std::size_t behind, std::size_t ahead) {
    if (width < result.width - 1e-9 * std::fabs(result.width))
      result = {width, kind, behind, ahead};
    else
      result.width = std::min(result.width, width);  // the value is always the least; only the label is kept
  }
};

}  // namespace

Orientation_range::Orientation_range(double middle, double half_width)
    : middle_(middle),
      cos_middle_(std::cos(middle)),
      sin_middle_(std::sin(middle)),
      cos_delta_(std::cos(half_width)),
      sin_delta_(std::sin(half_width)) {}

Support_cone::Unit Orientation_range::turned(const Support_cone::Unit& u) const {
  return {cos_middle_ * u.x - sin_middle_ * u.y, sin_middle_ * u.x + cos_middle_ * u.y};
}

double Orientation_range::largest_cosine(const Support_cone& cone) const {
  const Support_cone::Unit begin = turned(cone.begin_direction), end = turned(cone.end_direction);
  // Narrower than a half turn, the cone holds the track's direction at the
  // middle where its begin lies on or below the track's line and its end on
  // or above it. Otherwise its directions over the range, its own widened by
  // the half width, hold it only within the half width of an end; and where
  // they do not, their cosine is largest at one of those ends.
  if (begin.y <= 0 && end.y >= 0) return 1;
  const auto widened = [&](const Support_cone::Unit& u) {
    return u.x > 0 && std::fabs(u.y) <= sin_delta_ ? 1.0 : u.x * cos_delta_ + std::fabs(u.y) * sin_delta_;
  };
  return std::max(widened(begin), widened(end));
}

double Orientation_range::least_cosine(const Support_cone::Unit& direction) const {
  const Support_cone::Unit u = turned(direction);
  if (u.x < 0 && std::fabs(u.y) <= sin_delta_) return -1;
  return u.x * cos_delta_ - std::fabs(u.y) * sin_delta_;
}

Orientation_range::Reaches Orientation_range::least_reaches(const Support_cone& cone) const {
  // An evaluation turns the cone's chords at its ends and takes their
  // reaches from products: as a corner (the larger of each, both ways) or
  // as a curve, whose low end is the end chord with the smaller rear reach,
  // and so the larger front one. Either way it sees a chord reaching at
  // least the smaller of the two ends' rear reaches behind C and the larger
  // of their front reaches ahead of it. (Not the distance from C to the star
  // hull along the track: on an edge seen almost edge-on that is badly
  // conditioned, and came out above what the evaluation saw. Nor a curve's
  // high end, whose front reach the evaluation computes from the curve's
  // formula, which can fall short of the product.)
  const double at_begin = least_cosine(cone.begin_direction), at_end = least_cosine(cone.end_direction);
  if (!(at_begin > 0) || !(at_end > 0)) return {0, 0};
  // (Less the rounding of the cosines, a few units in the last place of 1,
  // times the distance: the evaluation's own cosines may round lower.)
  const double rounding = 4e-16 * cone.farthest;
  return {std::max(0.0, std::min(cone.behind_at_begin * at_begin, cone.behind_at_end * at_end) - rounding),
          std::max(0.0, std::max(cone.ahead_at_begin * at_begin, cone.ahead_at_end * at_end) - rounding)};
}

Orientation_range Cone_index::arc_orientations(std::size_t arc) {
  // (A little over half the width, so that an alpha rounded into the arc
  // lies within it.)
  return Orientation_range(-pi + (static_cast<double>(arc) + 0.5) * arc_width, 0.5 * arc_width * (1 + 1e-9));
}

Cone_index::Cone_index(std::vector<Support_cone> all) : cones(std::move(all)) {
  for (const auto& cone : cones) farthest = std::max(farthest, cone.farthest);
  for (std::size_t first = 0; first < cones.size(); first += run_length) {
    Run run;
    run.first = first;
    run.last = std::min(first + run_length, cones.size()) - 1;
    for (std::size_t k = first; k <= run.last; ++k) {
      run.ahead = std::max(run.ahead, farthest_ahead(cones[k]));
      run.behind = std::max(run.behind, farthest_behind(cones[k]));
    }
    run.narrow = cones[run.last].end - cones[run.first].begin < 0.5 * pi;
    runs.push_back(run);
  }
  if (cones.empty()) return;
  arcs.resize(arc_count);
  Staircase staircase;
  std::vector<Listed_cone> found;
  for (std::size_t a = 0; a < arc_count; ++a) list_cones(*this, a, staircase, found);
}

Safe_width safe_width(const Cone_index& index, double alpha, const Evaluation_shortcuts& shortcuts) {
  // One reduction for the rotation and the search for the cone on the
  // track's direction, so that the two agree for any alpha.
  alpha = std::remainder(alpha, two_pi);
  // Scratch space kept per thread: an evaluation allocates nothing once the
  // vectors have grown to the part's size (the table and the search
  // evaluate thousands of times). It holds on to the largest part's size,
  // a few MB at 10^5 vertices, for the thread's life.
  thread_local Workspace workspace;
  Reaches& reaches = workspace.reaches;
  reaches_at(index, alpha, shortcuts, workspace.staircase, reaches);
  if (shortcuts.drop_dominated) drop_dominated(reaches, workspace.beyond);
  auto& corners = reaches.corners;
  auto& curves = reaches.curves;

  // Events: every rear reach at which a chord enters or a curve saturates,
  // farthest first (one sort; x = 0 closes the sweep).
  std::vector<Event>& events = workspace.events;
  events.clear();
  events.push_back({0.0, Event_kind::origin, 0});
  for (std::size_t i = 0; i < corners.size(); ++i) events.push_back({corners[i].behind, Event_kind::corner, i});
  for (std::size_t i = 0; i < curves.size(); ++i) {
    events.push_back({curves[i].high, Event_kind::curve_entry, i});
    events.push_back({curves[i].low, Event_kind::curve_saturation, i});
  }
  std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.x > b.x; });
  auto cone_of = [&](const Event& e) {
    switch (e.kind) {
      case Event_kind::corner: return corners[e.index].cone;
      case Event_kind::origin: return none;
      default: return curves[e.index].cone;
    }
  };

  Best best;
  // Beyond the longest rear reach nothing holds the part behind C.
  best.result = {events.front().x, Bound_kind::fall_backward, cone_of(events.front()), none};
  {
    double front = 0;
    std::size_t front_cone = none;
    for (const auto& c : corners)
      if (c.ahead > front) front = c.ahead, front_cone = c.cone;
    for (const auto& c : curves)
      if (c.ahead_at_low > front) front = c.ahead_at_low, front_cone = c.cone;
    best.offer(front, Bound_kind::fall_forward, none, front_cone);
  }

  double constant = 0;  // the largest front reach that no longer depends on x
  std::size_t constant_cone = none;
  std::vector<std::size_t>& growing = workspace.growing;
  growing.clear();

  // At a candidate x found in closed form, the reach there of the curves
  // that define it, known in closed form too: where a curve falls steeply
  // from its low end (C very near an edge's line), x rounds onto that end or
  // a step past it, where the curve's formula gives the low end's reach, or
  // almost none, instead.
  struct Known_reach {
    std::size_t curve = none, other_curve = none;  // indices into curves
    double reach = 0;
  };
  auto reach_of = [&](std::size_t g, double x, const Known_reach& known) {
    return g == known.curve || g == known.other_curve ? known.reach : curves[g].ahead_at(x);
  };
  // h(x) on the current interval, and which cone gives it.
  auto front_reach = [&](double x, const Known_reach& known) {
    double value = constant;
    std::size_t cone = constant_cone;
    for (std::size_t g : growing) {
      const double r = reach_of(g, x, known);
      if (r > value) value = r, cone = curves[g].cone;
    }
    return std::make_pair(value, cone);
  };
  auto offer_at = [&](double x, std::size_t behind_cone, const Known_reach& known = {}) {
    auto [front, ahead_cone] = front_reach(x, known);
    // Where the cone that sets x also reaches (to rounding) as far ahead as
    // the best, it is the bound: one cone's shortest chord, not a pair.
    for (std::size_t g : growing)
      if (curves[g].cone == behind_cone && reach_of(g, x, known) >= front * (1 - 1e-9)) ahead_cone = behind_cone;
    // Just past x = 0 only chords that reach behind C count: where C lies
    // outside the part, those may reach less far ahead than the part's front.
    if (behind_cone == none) {
      best.offer(x + front, Bound_kind::topple_between, none, ahead_cone);
      return;
    }
    if (front <= 0) {
      best.offer(x, Bound_kind::fall_backward, behind_cone, none);
      return;
    }
    best.offer(x + front, behind_cone == ahead_cone ? Bound_kind::topple : Bound_kind::topple_between, behind_cone,
               ahead_cone);
  };

  for (std::size_t i = 0; i < events.size();) {
    // Apply every event at this rear reach.
    const double upper = events[i].x;
    const std::size_t upper_cone = cone_of(events[i]);
    const double constant_before = constant;
    bool saturated = false;
    std::size_t j = i;
    // (The first always: a reach that came out NaN must not stall the sweep.)
    for (; j < events.size() && (j == i || events[j].x == upper); ++j) {
      const Event& e = events[j];
      if (e.kind == Event_kind::corner) {
        if (corners[e.index].ahead > constant) constant = corners[e.index].ahead, constant_cone = corners[e.index].cone;
      } else if (e.kind == Event_kind::curve_entry) {
        if (curves[e.index].ahead_at_low > constant) {
          growing.push_back(e.index);
          curves[e.index].growing = true;
        }
      } else if (e.kind == Event_kind::curve_saturation) {
        Curve& c = curves[e.index];
        c.saturated = true;
        saturated = saturated || c.growing;
        if (c.ahead_at_low > constant) constant = c.ahead_at_low, constant_cone = c.cone;
      }
    }
    // A curve never reaches farther ahead than at its low end: once the
    // constant reaches that, the curve is dominated for good (and on parts
    // with many cones most curves are, which keeps this sweep near-linear).
    auto dominated = [&](std::size_t g) { return curves[g].saturated || curves[g].ahead_at_low <= constant; };
    if (constant != constant_before || saturated)
      growing.erase(std::remove_if(growing.begin(), growing.end(), dominated), growing.end());
    i = j;
    if (i == events.size()) break;
    const double lower = events[i].x;

    // x + h(x) on (lower, upper]: its infimum is at an end, where one curve's
    // horizontal length is least, or where h changes hands.
    offer_at(upper, upper_cone);
    offer_at(lower, cone_of(events[i]));
    // A candidate within rounding of the interval is taken at its nearer end
    // (one an ulp below the low end of a curve that falls steeply from it
    // was the curve's least length).
    const double rounding = 4 * std::numeric_limits<double>::epsilon() * upper;
    auto near_inside = [&](double x) { return x >= lower - rounding && x <= upper + rounding; };
    auto offer_inside = [&](double x, std::size_t behind_cone, const Known_reach& known) {
      if (near_inside(x)) offer_at(std::clamp(x, lower, upper), behind_cone, known);
    };
    for (std::size_t a = 0; a < growing.size(); ++a) {
      const std::size_t g = growing[a];
      const Curve& c = curves[g];
      // (There p x - k = sqrt(k), so R = x / sqrt(k).)
      const double least = (std::sqrt(c.k) + c.k) / c.p;
      offer_inside(least, c.cone, {g, none, least / std::sqrt(c.k)});
      // (p constant - 1, from the low end, as ahead_at is.)
      const double past_constant = (constant - c.ahead_at_low) * c.inverse_ahead_at_low + constant * c.k_over_low;
      if (constant > 0 && past_constant > 0) offer_inside(constant * c.k / past_constant, c.cone, {g, none, constant});
      for (std::size_t b = a + 1; b < growing.size(); ++b) {
        const Curve& d = curves[growing[b]];
        if (c.p == d.p) continue;
        const double crossing = (c.k - d.k) / (c.p - d.p);
        if (!near_inside(crossing)) continue;
        // (Both reach as far there: the reach of the one that falls less
        // steeply, whose formula rounds less, |dR/dx| = k (R / x)^2.)
        const double at = std::clamp(crossing, lower, upper);
        const double from_c = c.ahead_at(at), from_d = d.ahead_at(at);
        const bool c_steeper = c.k * from_c * from_c > d.k * from_d * from_d;
        offer_at(at, c.cone, {g, growing[b], c_steeper ? from_d : from_c});
      }
    }
  }
  if (best.result.width < 0) best.result.width = 0;
  return best.result;
}

}  // namespace partfeed::trap_detail
