#include "trap/support_cones.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace partfeed::trap_detail {

namespace {

constexpr double pi = 3.14159265358979323846264338327950;
constexpr double two_pi = 2 * pi;

// The distance from C along a break's direction (at `angle`) to `piece`'s
// edge. On a cone narrower than rounding, the break's rounded direction can
// miss its piece's edge (C on the edge's line to rounding gives 0 / 0): a
// crossing that is not finite, or nearer C than the edge's line or farther
// than both the piece's ends, is replaced by the piece's own end nearest in
// angle.
double end_distance(const Radial_piece& piece, const Plane_vector& direction, double angle) {
  const double crossing = radial_distance(piece, direction);
  constexpr double room = 1e-9;
  if (std::isfinite(crossing) && crossing >= piece.distance * (1 - room) &&
      crossing <= std::max(piece.at_begin, piece.at_end) * (1 + room))
    return crossing;
  const double from_begin = std::fabs(std::remainder(angle - piece.begin, two_pi));
  const double from_end = std::fabs(std::remainder(angle - piece.end, two_pi));
  return from_begin <= from_end ? piece.at_begin : piece.at_end;
}

Support_cone::Side side_of(const Radial_piece& piece) { return {piece.edge, piece.distance}; }

Plane_vector opposite(const Plane_vector& u) { return {-u.x, -u.y}; }

// At a break where both ends step (a piece begins there and another half a
// turn away), the chord there, with the farther limit each way, where
// neither the cone that ends there nor the one that begins there holds it.
std::optional<Support_cone> chord_between(const Support_cone& before, const Support_cone& after) {
  const bool ahead_after = after.ahead_at_begin > before.ahead_at_end;
  const bool behind_after = after.behind_at_begin > before.behind_at_end;
  if (ahead_after == behind_after || after.ahead_at_begin == before.ahead_at_end ||
      after.behind_at_begin == before.behind_at_end)
    return std::nullopt;
  Support_cone chord = after;
  chord.end = after.begin;
  chord.end_direction = after.begin_direction;
  if (!ahead_after) {
    chord.ahead = before.ahead;
    chord.ahead_normal = before.ahead_normal;
  }
  if (!behind_after) {
    chord.behind = before.behind;
    chord.behind_normal = before.behind_normal;
  }
  chord.ahead_at_begin = chord.ahead_at_end = std::max(after.ahead_at_begin, before.ahead_at_end);
  chord.behind_at_begin = chord.behind_at_end = std::max(after.behind_at_begin, before.behind_at_end);
  chord.farthest = std::max(chord.ahead_at_begin, chord.behind_at_begin);
  return chord;
}

// The angle of `direction`, among the pieces' begins (which run one turn
// from `origin`): taken as the begins' are, so that it sorts among them as
// the directions do.
double angle_among_begins(const Plane_vector& direction, double origin) {
  double angle = std::atan2(direction.y, direction.x);
  if (angle < 0) angle += two_pi;
  if (angle - two_pi >= origin) return angle - two_pi;
  return angle < origin ? angle + two_pi : angle;
}

// The angle of the break half a turn from `piece`'s begin: on the side of
// the begin near it that the star hull decided exactly (its own angle where
// exactly opposite, else at least an ulp to that side).
double opposite_angle(const std::vector<Radial_piece>& pieces, const Radial_piece& piece) {
  const double origin = pieces.front().begin;
  const double rounded = angle_among_begins(opposite(piece.begin_direction), origin);
  const Radial_piece::Opposite& near = piece.opposite;
  if (near.piece == no_piece) return rounded;
  const double begin = pieces[near.piece].begin;
  if (near.side == 0) return begin;
  // (Signed: one of the two can lie at the turn's end, the other at its start.)
  const double past_begin = std::remainder(rounded - begin, two_pi);
  if (near.side > 0) return past_begin > 0 ? rounded : std::nextafter(begin, origin + two_pi);
  if (past_begin < 0) return rounded;
  // (Before the first begin is the end of the turn.)
  return near.piece == 0 ? std::nextafter(origin + two_pi, origin) : std::nextafter(begin, origin);
}

}  // namespace

std::vector<Support_cone> support_cones(const Star_hull& hull) {
  const auto& pieces = hull.pieces;
  // The cones' ends: the pieces' begins and their opposites, each with a
  // vector along it and which piece begins there or half a turn away.
  // And, where the star hull crossed a piece's edge exactly along the
  // break's direction or the opposite one, that piece and the distance.
  struct Crossing {
    std::size_t piece = no_piece;
    double distance = 0;
  };
  struct Break {
    double angle;
    Plane_vector direction;
    std::size_t begins = no_edge, opposite_begins = no_edge;
    Crossing ahead, behind;
  };
  std::vector<Break> breaks;
  breaks.reserve(2 * pieces.size() + 1);
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const Radial_piece& p = pieces[k];
    const Crossing exact{p.opposite.holding, p.opposite.distance};
    breaks.push_back({p.begin, p.begin_direction, k, no_edge, {}, exact});
    breaks.push_back({opposite_angle(pieces, p), opposite(p.begin_direction), no_edge, k, exact, {}});
  }
  // (Stable: breaks of one kind at one angle stay in the pieces' order.)
  std::stable_sort(breaks.begin(), breaks.end(), [](const Break& a, const Break& b) { return a.angle < b.angle; });
  // One break per angle, with what begins there either way. Where pieces
  // begin at one rounded angle (directions from C within rounding of each
  // other), the last of them in the pieces' order holds beyond it (the
  // others are narrower than rounding, and their chords are lost, as they
  // were when cones took their pieces from the middle's angle); so does the
  // last of the pieces that begin half a turn away.
  std::vector<Break> merged;
  for (const Break& b : breaks) {
    if (merged.empty() || merged.back().angle != b.angle) {
      merged.push_back(b);
      continue;
    }
    Break& m = merged.back();
    if (b.begins != no_edge) {
      m.begins = b.begins;
      m.direction = b.direction;
      m.behind = b.behind;
    }
    if (b.opposite_begins != no_edge) {
      m.opposite_begins = b.opposite_begins;
      m.ahead = b.ahead;
    }
  }
  merged.push_back(merged.front());
  merged.back().angle += two_pi;

  // A piece begins there, and another half a turn away: both ends of the
  // chord there can step.
  const auto steps_both_ways = [](const Break& b) { return b.begins != no_edge && b.opposite_begins != no_edge; };
  const std::size_t count = pieces.size();
  // The pieces at a cone's two ends follow from the breaks' order: the one
  // ahead changes where a piece begins, the one behind where a piece begins
  // half a turn away. (Not from a rounded angle half a turn from the cone's
  // middle: on a sliver of a cone, that lands past a begin.) Before the
  // first break, the last of each kind holds.
  std::size_t ahead_index = no_piece, behind_index = no_piece;
  for (std::size_t k = 0; k + 1 < merged.size(); ++k) {
    if (merged[k].begins != no_edge) ahead_index = merged[k].begins;
    if (merged[k].opposite_begins != no_edge) behind_index = merged[k].opposite_begins;
  }
  std::vector<Support_cone> cones;
  cones.reserve(merged.size());
  for (std::size_t k = 0; k + 1 < merged.size(); ++k) {
    const Break& first = merged[k];
    const Break& last = merged[k + 1];
    if (first.begins != no_edge) ahead_index = first.begins;
    if (first.opposite_begins != no_edge) behind_index = first.opposite_begins;
    if (!(last.angle > first.angle)) continue;
    const Radial_piece& ahead = pieces[ahead_index];
    const Radial_piece& behind = pieces[behind_index];
    Support_cone cone;
    cone.begin = first.angle;
    cone.end = last.angle;
    cone.ahead = side_of(ahead);
    cone.behind = side_of(behind);
    cone.begin_direction = {std::cos(cone.begin), std::sin(cone.begin)};
    cone.end_direction = {std::cos(cone.end), std::sin(cone.end)};
    cone.ahead_normal = {ahead.normal.x, ahead.normal.y};
    cone.behind_normal = {behind.normal.x, behind.normal.y};
    // Where a piece ends at the cone's end, its own distance there (a
    // vertex's, where one lies there); else the distance along the break,
    // the exact crossing where the star hull made one.
    const auto crossed = [&](const Crossing& exact, std::size_t piece, const Plane_vector& direction, double angle) {
      return exact.piece == piece ? exact.distance : end_distance(pieces[piece], direction, angle);
    };
    cone.ahead_at_begin =
        first.begins == ahead_index ? ahead.at_begin : crossed(first.ahead, ahead_index, first.direction, cone.begin);
    cone.ahead_at_end = last.begins == (ahead_index + 1) % count
                            ? ahead.at_end
                            : crossed(last.ahead, ahead_index, last.direction, cone.end);
    cone.behind_at_begin = first.opposite_begins == behind_index
                               ? behind.at_begin
                               : crossed(first.behind, behind_index, opposite(first.direction), cone.begin + pi);
    cone.behind_at_end = last.opposite_begins == (behind_index + 1) % count
                             ? behind.at_end
                             : crossed(last.behind, behind_index, opposite(last.direction), cone.end + pi);
    cone.farthest = std::max({cone.ahead_at_begin, cone.ahead_at_end, cone.behind_at_begin, cone.behind_at_end});
    if (steps_both_ways(first) && !cones.empty() && cones.back().end == cone.begin)
      if (const auto chord = chord_between(cones.back(), cone)) cones.push_back(*chord);
    cones.push_back(cone);
  }
  // (And where the turn closes.)
  if (steps_both_ways(merged.front()) && cones.size() > 1 && cones.back().end == cones.front().begin + two_pi)
    if (const auto chord = chord_between(cones.back(), cones.front())) cones.insert(cones.begin(), *chord);
  return cones;
}

}  // namespace partfeed::trap_detail
