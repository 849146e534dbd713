// The choice of a guillotine trap on F_safe (MODEL.md section 4): every
// allowed shift s = 90 deg - phi is searched, not only those that put the
// preferred orientation on a maximum of F_safe (the seed's incomplete rule),
// and the shift that gives the preferred orientation the widest lead over
// all others is taken, with the width in the middle of that lead.

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "partfeed/errors.h"
#include "partfeed/guillotine_trap.h"

namespace partfeed {

namespace {

constexpr double pi = 3.14159265358979323846264338327950;
constexpr double degree = pi / 180;
// Shifts whose lead is below this fraction of the part's largest safe width
// cannot be told from a tie by the evaluation (doubles on exact structure).
constexpr double lead_resolution = 1e-9;
constexpr int refinement_candidates = 4;
// Longest part, relative to its width, whose safe widths doubles resolve
// with room for the search's and the check's tolerances.
constexpr double max_aspect_ratio = 1e6;
// The shift of largest lead only seeds the choice of phi, which is then set
// at the middle of its feeding range: a few thousandths of a degree will do.
constexpr int golden_iterations = 12;
// Ends of the feeding ranges, in degrees (reported to three decimals).
constexpr double range_end_precision = 1e-4;

double wrap_360(double a) {
  a = std::fmod(a, 360.0);
  return a < 0 ? a + 360.0 : a;
}

double alpha_of(const Stable_orientation& s) { return wrap_360(270.0 - s.contact_normal.degrees()); }

// F_safe(alpha_j + s) for every j, from a table (`interpolate`) or directly.
struct Shift_values {
  double preferred = 0;
  double strongest_other = 0;  // 0 when there is no other orientation
  double lead() const { return preferred - strongest_other; }
};

class Shift_search {
 public:
  // `slack`: a bound on how far F_safe can be from the table's linear
  // interpolation within a step of a sample (see design_for).
  Shift_search(const Safe_function& safe, std::vector<double> alphas, std::size_t preferred, double slack)
      : safe_(safe), table_(safe.samples()), alphas_(std::move(alphas)), preferred_(preferred), slack_(slack),
        all_(alphas_.size()) {
    for (std::size_t j = 0; j < all_.size(); ++j) all_[j] = j;
  }

  // F_safe evaluated directly at every orientation.
  Shift_values direct(double shift) const { return direct(shift, all_); }

  // The same over `others` only (plus the preferred orientation): refining a
  // shift needs only the orientations that can be the strongest near it.
  // Branch and bound: the table's linear interpolation is within half the
  // slack of F_safe everywhere, so once the strongest found exceeds an
  // orientation's tabled value by more than that, it cannot be overtaken.
  Shift_values direct(double shift, const std::vector<std::size_t>& others) const {
    Shift_values v;
    v.preferred = safe_(alphas_[preferred_] + shift);
    std::vector<std::pair<double, std::size_t>> by_table;
    by_table.reserve(others.size());
    for (std::size_t j : others)
      if (j != preferred_) by_table.push_back({from_table(alphas_[j] + shift), j});
    std::sort(by_table.begin(), by_table.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (const auto& [tabled, j] : by_table) {
      if (tabled + 0.5 * slack_ < v.strongest_other) break;
      v.strongest_other = std::max(v.strongest_other, safe_(alphas_[j] + shift));
    }
    return v;
  }

  // The orientations whose tabled safe width near `shift` comes within
  // `slack` of the strongest other one: the only ones that can be strongest
  // within a table step of it.
  std::vector<std::size_t> rivals(double shift, double slack) const {
    const double step = Safe_function::sample_step_degrees();
    std::vector<double> reach(alphas_.size(), 0);
    double strongest = 0;
    for (std::size_t j = 0; j < alphas_.size(); ++j) {
      if (j == preferred_) continue;
      for (double d : {-step, 0.0, step}) reach[j] = std::max(reach[j], from_table(alphas_[j] + shift + d));
      strongest = std::max(strongest, reach[j]);
    }
    std::vector<std::size_t> out;
    for (std::size_t j = 0; j < alphas_.size(); ++j)
      if (j != preferred_ && reach[j] >= strongest - slack) out.push_back(j);
    return out;
  }

  Shift_values interpolated(double shift) const {
    Shift_values v;
    for (std::size_t j = 0; j < alphas_.size(); ++j) {
      const double w = from_table(alphas_[j] + shift);
      if (j == preferred_)
        v.preferred = w;
      else
        v.strongest_other = std::max(v.strongest_other, w);
    }
    return v;
  }

  // The shift in [low, high] with the largest direct lead, by golden-section
  // search over `others` (the lead is continuous but not unimodal, so this
  // finds the best shift of the neighbourhood).
  double refine(double low, double high, const std::vector<std::size_t>& others) const {
    const double ratio = 0.5 * (std::sqrt(5.0) - 1);
    double a = low, b = high;
    double c = b - ratio * (b - a), d = a + ratio * (b - a);
    double fc = direct(c, others).lead(), fd = direct(d, others).lead();
    for (int i = 0; i < golden_iterations; ++i) {
      if (fc > fd) {
        b = d, d = c, fd = fc;
        c = b - ratio * (b - a), fc = direct(c, others).lead();
      } else {
        a = c, c = d, fc = fd;
        d = a + ratio * (b - a), fd = direct(d, others).lead();
      }
    }
    return fc > fd ? c : d;
  }

  bool feeds(double shift, double width) const { return feeds(shift, width, all_); }
  // Whether the cut of `width` feeds at `shift`, evaluating only the
  // orientations whose tabled safe width comes within half the slack of it.
  bool feeds(double shift, double width, const std::vector<std::size_t>& others) const {
    if (safe_(alphas_[preferred_] + shift) < width) return false;
    std::vector<std::pair<double, std::size_t>> by_table;
    for (std::size_t j : others) {
      const double tabled = from_table(alphas_[j] + shift);
      if (j != preferred_ && tabled + 0.5 * slack_ >= width) by_table.push_back({tabled, j});
    }
    std::sort(by_table.begin(), by_table.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (const auto& entry : by_table)
      if (safe_(alphas_[entry.second] + shift) >= width) return false;
    return true;
  }

  bool feeds_on_table(double shift, double width) const {
    const Shift_values v = interpolated(shift);
    return v.preferred >= width && v.strongest_other < width;
  }

  // From a shift that feeds, the end of its feeding interval toward `limit`:
  // walked on the table in sample steps to the first step that the table
  // says does not feed, confirmed directly, then bisected directly between
  // it and the last shift confirmed to feed.
  double feeding_end(double shift, double width, double limit) const {
    const double step = Safe_function::sample_step_degrees() * (limit > shift ? 1 : -1);
    double confirmed = shift, at = shift;
    for (;;) {
      double next = at + step;
      if ((step > 0 && next > limit) || (step < 0 && next < limit)) next = limit;
      if (next == at) return feeds(at, width, near(at, at, width)) ? at : bisect(confirmed, at, width);
      at = next;
      if (feeds_on_table(at, width)) continue;
      if (feeds(at, width, near(at, at, width))) {
        confirmed = at;
        continue;
      }
      return bisect(confirmed, at, width);
    }
  }

  // The orientations other than the preferred one whose tabled safe width
  // comes within the slack of `width` between shifts a and b (widened by a
  // step): no other can reach the width there.
  std::vector<std::size_t> near(double a, double b, double width) const {
    const double step = Safe_function::sample_step_degrees();
    std::vector<std::size_t> others;
    for (std::size_t j = 0; j < alphas_.size(); ++j) {
      if (j == preferred_) continue;
      double reach = 0;
      for (double s : {std::min(a, b) - step, a, b, std::max(a, b) + step})
        reach = std::max(reach, from_table(alphas_[j] + s));
      if (reach >= width - slack_) others.push_back(j);
    }
    return others;
  }

  // A boundary between a shift that feeds and one that does not, bisected
  // over the orientations that can reach the width near the bracket.
  double bisect(double good, double bad, double width) const {
    const std::vector<std::size_t> others = near(good, bad, width);
    while (std::fabs(bad - good) > range_end_precision) {
      const double middle = 0.5 * (good + bad);
      (feeds(middle, width, others) ? good : bad) = middle;
    }
    return good;
  }

 private:
  double from_table(double alpha) const {
    const double step = Safe_function::sample_step_degrees();
    double u = std::fmod(alpha, 180.0) / step;
    if (u < 0) u += table_.size();
    const std::size_t i = static_cast<std::size_t>(u) % table_.size();
    const double f = u - std::floor(u);
    return table_[i] * (1 - f) + table_[(i + 1) % table_.size()] * f;
  }

  const Safe_function& safe_;
  const std::vector<double>& table_;
  std::vector<double> alphas_;
  std::size_t preferred_;
  double slack_;
  std::vector<std::size_t> all_;
};

std::string orientation_name(int index) { return "orientation " + std::to_string(index); }

// The hull's width: the least distance between two parallel lines enclosing
// it, attained with one line through a hull edge (rotating calipers).
double hull_width(const Part& part) {
  std::vector<std::array<double, 2>> hull;
  for (const auto& v : part.hull())
    hull.push_back({Rational(v.x - part.center_of_mass().x).get_d(), Rational(v.y - part.center_of_mass().y).get_d()});
  const std::size_t n = hull.size();
  double least = INFINITY;
  std::size_t far = 1;
  auto distance = [&](std::size_t i, std::size_t k) {
    const auto& a = hull[i];
    const auto& b = hull[(i + 1) % n];
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    return std::fabs(ex * (hull[k][1] - a[1]) - ey * (hull[k][0] - a[0])) / std::hypot(ex, ey);
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t steps = 0; steps < n && distance(i, (far + 1) % n) > distance(i, far); ++steps) far = (far + 1) % n;
    least = std::min(least, distance(i, far));
  }
  return least;
}

std::vector<Trap_orientation> describe_orientations(const Push_function& push) {
  std::vector<Trap_orientation> out;
  for (const auto& s : push.stable_orientations()) {
    Trap_orientation o;
    o.index = s.index;
    o.contact_normal_degrees = s.contact_normal.degrees();
    o.alpha_degrees = alpha_of(s);
    o.probability = s.probability;
    out.push_back(o);
  }
  return out;
}

// Fills in the safe widths at `shift` and the independent check's verdicts.
void evaluate_design(const Part& part, const Push_function& push, const Safe_function& safe, double shift,
                     Trap_design& design) {
  const Trap_check check = check_guillotine_trap(part, push, design.trap.phi_degrees, design.trap.width);
  for (std::size_t j = 0; j < design.orientations.size(); ++j) {
    Trap_orientation& o = design.orientations[j];
    o.safe_width = safe(o.alpha_degrees + shift);
    o.passes = o.safe_width >= design.trap.width;
    o.physically_carried = check.orientations[j].physically_carried;
    o.sweep_width_lower = check.orientations[j].sweep_width_lower;
    o.sweep_width_upper = check.orientations[j].sweep_width_upper;
    if (o.index != design.preferred && o.physically_carried) design.physical_disagreements.push_back(o.index);
  }
  design.verified = check.feeds(design.preferred);
  for (std::size_t j = 0; j < design.orientations.size(); ++j)
    if (design.orientations[j].passes != check.orientations[j].passes) design.verified = false;
}

Trap_design design_for(const Part& part, const Push_function& push, const Safe_function& safe, int preferred,
                       const Trap_options& options) {
  Trap_design design;
  design.preferred = preferred;
  design.orientations = describe_orientations(push);
  const auto& stable = push.stable_orientations();
  const std::size_t p = static_cast<std::size_t>(preferred - 1);

  if (stable.size() == 1) {
    design.reason = No_trap_reason::single_orientation;
    design.message = "the part has a single stable orientation: every part already arrives in it, no trap is needed";
    return design;
  }
  for (std::size_t j = 0; j < stable.size(); ++j) {
    if (j != p && stable[j].contact_normal == stable[p].contact_normal.opposite()) {
      design.reason = No_trap_reason::parallel_stable_edges;
      design.parallel_to = stable[j].index;
      design.message = orientation_name(preferred) + " rests on an edge parallel to that of " +
                       orientation_name(stable[j].index) +
                       " (180 degrees apart): F_safe has period 180 degrees, so no guillotine trap can pass one "
                       "and drop the other";
      return design;
    }
  }


  // Allowed shifts s = 90 - phi.
  const double margin_angle = options.min_trap_angle_degrees;
  const double low = options.gap_only ? 0 : margin_angle - 90, high = options.gap_only ? 0 : 90 - margin_angle;
  const bool open_ends = !options.gap_only && margin_angle == 0;

  double scale = 0;  // the widest safe width of any orientation
  for (double w : safe.samples()) scale = std::max(scale, w);
  // F_safe is Lipschitz with constant 2 r (r the largest distance from C to
  // the hull, per radian): turning the part moves every support segment's
  // reaches by at most r times the angle, and the widest gap that the down-
  // closure of the reaches admits by at most twice that. So the table's
  // linear interpolation errs by at most r h (h its step in radians), and
  // within half a step of a point where F_safe is known it moves by at most
  // r h more.
  double radius = 0;
  for (const auto& v : part.hull())
    radius = std::max(radius, std::hypot(Rational(v.x - part.center_of_mass().x).get_d(),
                                         Rational(v.y - part.center_of_mass().y).get_d()));
  const double interpolation_slack = 2 * radius * Safe_function::sample_step_degrees() * degree;
  // Safe widths are evaluated in doubles: a part far longer than it is
  // wide has features that rounding at its length swamps, and neither the
  // search nor the brute-force check could tell its orientations apart.
  const double width = hull_width(part);
  if (!(width * max_aspect_ratio >= part.diameter())) {
    std::ostringstream out;
    out << "the part is " << part.diameter() / width << " times as long as it is wide; guillotine-trap design "
        << "evaluates safe widths in double precision and needs a ratio below " << max_aspect_ratio;
    throw Limit_exceeded(out.str());
  }
  std::vector<double> alphas;
  for (const auto& s : stable) alphas.push_back(alpha_of(s));
  const Shift_search search(safe, alphas, p, interpolation_slack);
  std::vector<double> candidates;
  if (options.gap_only) {
    candidates.push_back(0);
  } else {
    // Coarse: every table step, interpolated; keep the best local maxima.
    const double step = Safe_function::sample_step_degrees();
    std::vector<std::pair<double, double>> grid;  // (shift, lead)
    for (double s = low; s <= high + 1e-12; s += step) {
      const double shift = std::min(s, high);
      if (open_ends && (shift <= -90 || shift >= 90)) continue;
      grid.push_back({shift, search.interpolated(shift).lead()});
    }
    std::vector<std::pair<double, double>> maxima;
    for (std::size_t i = 0; i < grid.size(); ++i) {
      const bool left = i == 0 || grid[i].second >= grid[i - 1].second;
      const bool right = i + 1 == grid.size() || grid[i].second >= grid[i + 1].second;
      if (left && right) maxima.push_back(grid[i]);
    }
    std::sort(maxima.begin(), maxima.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    if (maxima.size() > refinement_candidates) maxima.resize(refinement_candidates);
    for (const auto& m : maxima) {
      // A lead this far below zero is negative near this sample too, and
      // one this far below the best cannot overtake it (each of the two
      // safe widths in a lead errs by up to the slack).
      if (m.second < -2 * interpolation_slack || m.second < maxima.front().second - 4 * interpolation_slack) continue;
      const double a = std::max(low, m.first - step), b = std::min(high, m.first + step);
      // Refined against the orientations close to the strongest near the
      // sample only: this picks the shift (and phi is then centred in its
      // range anyway), whose lead is evaluated against all of them.
      double refined = search.refine(a, b, search.rivals(m.first, 0.5 * interpolation_slack));
      if (open_ends) refined = std::clamp(refined, -90 + 1e-9, 90 - 1e-9);
      candidates.push_back(refined);
    }
    if (candidates.empty()) candidates.push_back(maxima.front().first);
  }

  // Best lead first.
  std::vector<std::pair<double, Shift_values>> ranked;
  // Against every orientation that can be the strongest at the shift: those
  // within twice the slack of the table's strongest there (no other can
  // reach the strongest's true safe width).
  auto lead_at = [&](double shift) { return search.direct(shift, search.rivals(shift, 2 * interpolation_slack)); };
  for (double shift : candidates) ranked.push_back({shift, lead_at(shift)});
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.second.lead() > b.second.lead(); });

  const Shift_values best = ranked.front().second;
  design.trap.phi_degrees = 90 - ranked.front().first;
  if (!(best.lead() > lead_resolution * scale)) {
    design.reason = No_trap_reason::no_separating_shift;
    design.best_shortfall = best.lead();
    std::ostringstream out;
    out << "no " << (options.gap_only ? "gap (phi = 90 degrees)" : "allowed cut angle")
        << " gives " << orientation_name(preferred) << " a wider safe width than every other orientation; at the best, phi = "
        << design.trap.phi_degrees << " degrees, it falls short by " << -best.lead();
    design.message = out.str();
    return design;
  }

  std::optional<Trap_design> first_verified;
  for (auto [shift, v] : ranked) {
    if (!(v.lead() > lead_resolution * scale)) break;
    Trap_design attempt = design;
    Guillotine_trap& trap = attempt.trap;
    double shift_low = shift, shift_high = shift;
    auto set_width = [&](const Shift_values& at) {
      trap.width = 0.5 * (at.preferred + at.strongest_other);
      trap.width_min = at.strongest_other;
      trap.width_max = at.preferred;
    };
    set_width(v);
    if (!options.gap_only) {
      shift_low = search.feeding_end(shift, trap.width, low);
      shift_high = search.feeding_end(shift, trap.width, high);
      // The shift of largest lead may sit near an end of its feeding range
      // (or on the allowed limit): set phi at the middle of that range so
      // that both tolerances are useful, and the width at the middle of its
      // range there.
      const double middle = 0.5 * (shift_low + shift_high);
      const Shift_values at_middle = lead_at(middle);
      if (at_middle.lead() > lead_resolution * scale) {
        shift = middle;
        set_width(at_middle);
        shift_low = search.feeding_end(shift, trap.width, low);
        shift_high = search.feeding_end(shift, trap.width, high);
      }
    }
    trap.phi_degrees = 90 - shift;
    trap.phi_min_degrees = 90 - shift_high;
    trap.phi_max_degrees = 90 - shift_low;
    evaluate_design(part, push, safe, shift, attempt);
    if (!attempt.verified) continue;
    attempt.status = Trap_status::designed;
    // A trap that the physical rule says carries a rejected orientation
    // across does not work in practice: keep looking among the candidates
    // for one that it does not, else return the best with its report.
    if (attempt.physical_disagreements.empty()) return attempt;
    if (!first_verified) first_verified = std::move(attempt);
  }
  if (first_verified) return *first_verified;
  throw std::logic_error("guillotine trap: the brute-force check rejected every candidate design for " +
                         orientation_name(preferred) + " of " + (part.name().empty() ? "the part" : part.name()));
}

}  // namespace

double Guillotine_trap::phi_tolerance_degrees() const {
  return std::min(phi_degrees - phi_min_degrees, phi_max_degrees - phi_degrees);
}
double Guillotine_trap::width_tolerance() const { return std::min(width - width_min, width_max - width); }
double Guillotine_trap::opening_length() const { return width / std::sin(phi_degrees * degree); }

void validate(const Trap_options& options, const Push_function& push) {
  if (options.orientation < 0 || static_cast<std::size_t>(options.orientation) > push.size())
    throw Invalid_option("--orientation " + std::to_string(options.orientation) +
                         ": the part's stable orientations are numbered 1 to " + std::to_string(push.size()));
  if (!std::isfinite(options.min_trap_angle_degrees) || options.min_trap_angle_degrees < 0 ||
      options.min_trap_angle_degrees >= 90)
    throw Invalid_option("the minimum trap angle must lie in [0, 90) degrees");
}

namespace {

// For a cut angle that separates nothing, the safe widths at the best one.
Trap_design with_widths_at_best_phi(Trap_design design, const Safe_function& safe) {
  if (design.reason == No_trap_reason::no_separating_shift)
    for (auto& o : design.orientations) o.safe_width = safe(o.alpha_degrees + 90 - design.trap.phi_degrees);
  return design;
}

}  // namespace

Trap_design design_guillotine_trap(const Part& part, const Push_function& push, const Safe_function& safe,
                                   const Trap_options& options) {
  validate(options, push);
  if (options.orientation != 0)
    return with_widths_at_best_phi(design_for(part, push, safe, options.orientation, options), safe);

  // The most probable orientation that some trap feeds.
  std::vector<std::size_t> order(push.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return push.stable_orientations()[a].probability > push.stable_orientations()[b].probability;
  });
  Trap_design first;
  for (std::size_t k = 0; k < order.size(); ++k) {
    Trap_design d = design_for(part, push, safe, push.stable_orientations()[order[k]].index, options);
    if (d.status == Trap_status::designed) return d;
    if (k == 0) first = std::move(d);
  }
  if (first.reason != No_trap_reason::single_orientation)
    first.message = "no stable orientation can be fed; the most probable, " + first.message;
  return with_widths_at_best_phi(std::move(first), safe);
}

}  // namespace partfeed
