#include "partfeed/trap_report.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <vector>

#include "io/number_format.h"
#include "io/radians.h"
#include "io/table_row.h"

namespace partfeed {

namespace {

// Below these a trap's ranges are narrower than a machined cut holds (about
// ISO 2768 fine: a few arc minutes, a few hundredths of a millimetre on a
// part some centimetres across): the report warns.
constexpr double tight_phi_tolerance_degrees = 0.1;
constexpr double tight_width_tolerance = 1e-3;  // of the part's diameter

// Decimal places that give a length about `significant` digits relative to
// the part's size (lengths are in input units, whatever they are).
int length_digits(const Part& part, int significant) {
  const double d = part.diameter();
  const int magnitude = d > 0 && std::isfinite(d) ? static_cast<int>(std::floor(std::log10(d))) : 0;
  // (No upper clamp: parts reach down to 1e-140, and a fixed number of
  // places would print their widths as 0.)
  return std::max(significant - 1 - magnitude, 0);
}

// Decimal places that show a tolerance to about two significant digits, and
// no fewer than `at_least` (a width of 8682.5 +- 0.49 is not 8683 +- 0).
int tolerance_digits(double tolerance, int at_least) {
  if (!(tolerance > 0) || !std::isfinite(tolerance)) return at_least;
  return std::max(at_least, 1 - static_cast<int>(std::floor(std::log10(tolerance))));
}

bool disagrees(const Trap_design& design, int index) {
  const auto& d = design.physical_disagreements;
  return std::find(d.begin(), d.end(), index) != d.end();
}

// The safe widths shown: at the design, or at the best phi found when no phi
// separates; none when no width was evaluated (an exact no-trap answer).
std::vector<std::optional<double>> shown_safe_widths(const Trap_design& design) {
  std::vector<std::optional<double>> widths;
  const bool evaluated =
      design.status == Trap_status::designed || design.reason == No_trap_reason::no_separating_shift;
  for (const Trap_orientation& o : design.orientations)
    widths.push_back(evaluated ? std::optional<double>(o.safe_width) : std::nullopt);
  return widths;
}

std::string allowed_angles(const Trap_options& options) {
  if (options.gap_only) return "phi = 90 only (--gap)";
  if (options.min_trap_angle_degrees > 0)
    return "[" + decimal(options.min_trap_angle_degrees, 3) + ", " + decimal(180 - options.min_trap_angle_degrees, 3) +
           "] (--min-trap-angle)";
  return "(0, 180)";
}

const Trap_orientation* find_orientation(const Trap_design& design, int index) {
  for (const auto& o : design.orientations)
    if (o.index == index) return &o;
  return nullptr;
}

}  // namespace

const char* no_trap_reason_name(No_trap_reason reason) {
  switch (reason) {
    case No_trap_reason::none: return "none";
    case No_trap_reason::parallel_stable_edges: return "parallel_stable_edges";
    case No_trap_reason::no_separating_shift: return "no_separating_shift";
    case No_trap_reason::single_orientation: return "single_orientation";
  }
  return "none";
}

std::string trap_design_json(const Part& part, const Push_function& push, const Trap_design& design,
                             const Trap_options& options) {
  const int digits = length_digits(part, 10);
  const bool designed = design.status == Trap_status::designed;
  const auto widths = shown_safe_widths(design);
  nlohmann::json out;
  out["part"] = part.name();
  out["status"] = designed ? "designed" : "no_trap";
  out["preferred"] = design.preferred;
  if (const Trap_orientation* p = find_orientation(design, design.preferred))
    out["feed_rate"] = rounded(p->probability, 6);
  else
    out["feed_rate"] = nullptr;
  out["orientation_requested"] = options.orientation != 0;
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t j = 0; j < design.orientations.size(); ++j) {
    const Trap_orientation& o = design.orientations[j];
    nlohmann::json entry = {
        {"index", o.index},
        {"contact_normal_deg", rounded_turn(o.contact_normal_degrees, 6)},
        {"alpha_deg", rounded_turn(o.alpha_degrees, 6)},
        {"probability", rounded(o.probability, 6)},
    };
    if (widths[j])
      entry["safe_width"] = rounded(*widths[j], digits);
    else
      entry["safe_width"] = nullptr;
    if (designed) {
      entry["passes"] = o.passes;
      entry["physically_carried"] = o.physically_carried;
    } else {
      entry["passes"] = nullptr;
      entry["physically_carried"] = nullptr;
    }
    list.push_back(entry);
  }
  out["stable_orientations"] = list;
  if (designed) {
    const Guillotine_trap& t = design.trap;
    out["trap"] = {
        {"phi_deg", rounded(t.phi_degrees, 6)},
        {"width", rounded(t.width, digits)},
        {"phi_range_deg", {rounded(t.phi_min_degrees, 6), rounded(t.phi_max_degrees, 6)}},
        {"width_range", {rounded(t.width_min, digits), rounded(t.width_max, digits)}},
        {"phi_tolerance_deg", rounded(t.phi_tolerance_degrees(), 6)},
        {"width_tolerance", rounded(t.width_tolerance(), digits)},
        {"opening_length", rounded(t.opening_length(), digits)},
    };
  } else {
    out["trap"] = nullptr;
    out["reason"] = no_trap_reason_name(design.reason);
    out["message"] = design.message;
    if (design.reason == No_trap_reason::parallel_stable_edges) out["parallel_to"] = design.parallel_to;
    if (design.reason == No_trap_reason::no_separating_shift) {
      out["best_phi_deg"] = rounded(design.trap.phi_degrees, 6);
      out["best_shortfall"] = rounded(design.best_shortfall, digits);
    }
  }
  out["verified"] = designed && design.verified;
  out["physical_disagreements"] = design.physical_disagreements;
  out["gap_only"] = options.gap_only;
  out["min_trap_angle_deg"] = rounded(options.min_trap_angle_degrees, 6);
  out["symmetry_order"] = push.symmetry_order();
  return out.dump();
}

std::string trap_design_text(const Part& part, const Push_function& push, const Trap_design& design,
                             const Trap_options& options) {
  const int digits = length_digits(part, 5);
  const bool designed = design.status == Trap_status::designed;
  const auto widths = shown_safe_widths(design);
  std::ostringstream out;
  out << "part " << part.name() << ": " << push.size() << (push.size() == 1 ? " stable orientation" : " stable orientations")
      << ", symmetry order " << push.symmetry_order() << "\n";
  const Trap_orientation* preferred = find_orientation(design, design.preferred);
  const std::string rate = preferred ? " (feed rate " + decimal(preferred->probability, 4) + ")" : "";
  if (designed) {
    out << "guillotine trap feeding orientation " << design.preferred << rate
        << (options.orientation != 0 ? ", as asked" : ", the most probable orientation a trap can feed") << "\n";
  } else if (options.orientation != 0) {
    out << "guillotine trap for orientation " << design.preferred << rate << ", as asked\n";
  }
  out << "cut angles allowed: " << allowed_angles(options) << "\n\n";

  const char* width_header = designed ? "safe width" : design.reason == No_trap_reason::no_separating_shift ? "at best phi" : "safe width";
  out << table_row("  %5s  %14s  %14s  %11s  %11s  %s\n", "index", "contact normal", "alpha on track",
                "probability", width_header, "at the trap");
  bool footnote = false;
  for (std::size_t j = 0; j < design.orientations.size(); ++j) {
    const Trap_orientation& o = design.orientations[j];
    std::string verdict = "-";
    if (designed) {
      verdict = o.passes ? "passes" : "falls";
      if (o.index == design.preferred) verdict += " (fed)";
      if (disagrees(design, o.index)) {
        verdict += " *";
        footnote = true;
      }
    } else if (o.index == design.preferred) {
      verdict = "- (preferred)";
    }
    out << table_row("  %5d  %14s  %14s  %11s  %11s  %s\n", o.index,
                  decimal(rounded_turn(o.contact_normal_degrees, 3), 3).c_str(),
                  decimal(rounded_turn(o.alpha_degrees, 3), 3).c_str(),
                  decimal(o.probability, 4).c_str(), widths[j] ? decimal(*widths[j], digits).c_str() : "-",
                  verdict.c_str());
  }
  out << "  (angles in degrees: contact normal in the part frame, alpha the rotation onto the track)\n";
  if (footnote)
    out << "  * rejected by the support-segment rule but would be carried across (physical rule)\n";
  out << "\n";

  if (!designed) {
    out << "no trap: " << design.message << "\n";
    return out.str();
  }
  const Guillotine_trap& t = design.trap;
  const int phi_digits = tolerance_digits(t.phi_tolerance_degrees(), 3);
  const int width_digits = tolerance_digits(t.width_tolerance(), digits);
  out << "trap: phi = " << decimal(t.phi_degrees, phi_digits) << " degrees to the travel direction";
  if (options.gap_only) {
    out << " (a gap trap: --gap fixes phi)\n";
  } else {
    // (Any angle short of 0 or 180 degrees, with --min-trap-angle 0: an
    // open end, which rounding would print as the cut along the track.)
    const bool open_low = options.min_trap_angle_degrees == 0 && t.phi_min_degrees < 1e-5;
    const bool open_high = options.min_trap_angle_degrees == 0 && t.phi_max_degrees > 180 - 1e-5;
    out << ", feeds for phi in " << (open_low ? "(0" : "[" + decimal(t.phi_min_degrees, phi_digits)) << ", "
        << (open_high ? "180)" : decimal(t.phi_max_degrees, phi_digits) + "]") << " (+-"
        << decimal(t.phi_tolerance_degrees(), phi_digits) << ")\n";
  }
  out << "      width g = " << decimal(t.width, width_digits) << " (perpendicular to the cut), feeds for g in ("
      << decimal(t.width_min, width_digits) << ", " << decimal(t.width_max, width_digits) << "] (+-"
      << decimal(t.width_tolerance(), width_digits) << ")\n";
  out << "      opening along the track g / sin(phi) = " << decimal(t.opening_length(), digits) << "\n";
  std::vector<int> falling;
  for (const auto& o : design.orientations)
    if (o.index != design.preferred) falling.push_back(o.index);
  if (design.verified) {
    out << "verified by brute-force sweep: orientation " << design.preferred << " passes";
    if (!falling.empty())
      out << ", " << (falling.size() == 1 ? "orientation " : "orientations ") << orientation_list(falling)
          << (falling.size() == 1 ? " falls" : " fall");
    out << "\n";
  } else {
    out << "not verified: the brute-force sweep does not confirm this design\n";
  }
  if (std::sin(io::radians(t.phi_degrees)) < 0.1)
    out << "warning: the cut is within " << decimal(std::min(t.phi_degrees, 180 - t.phi_degrees), 3)
        << " degrees of the travel direction, so its opening along the track is " << decimal(t.opening_length() / part.diameter(), 1)
        << " part diameters long; --min-trap-angle keeps phi away from 0 and 180\n";
  // (A design is returned however narrow its ranges, when it is the one
  // that feeds; one narrower than a machined cut holds must say so.)
  const bool tight_phi = !options.gap_only && t.phi_tolerance_degrees() < tight_phi_tolerance_degrees;
  const bool tight_width = t.width_tolerance() < tight_width_tolerance * part.diameter();
  if (tight_phi || tight_width) {
    out << "warning: tight tolerances: the trap feeds only for";
    if (tight_phi && t.phi_tolerance_degrees() > 0)
      out << " phi within +-" << decimal(t.phi_tolerance_degrees(), phi_digits) << " degrees";
    else if (tight_phi)
      out << " phi = " << decimal(t.phi_degrees, phi_digits) << " (no range the search could prove, to 0.0001 degrees)";
    if (tight_phi && tight_width) out << " and";
    const double percent = 100 * t.width_tolerance() / part.diameter();
    if (tight_width)
      out << " g within +-" << decimal(t.width_tolerance(), width_digits) << " ("
          << decimal(percent, tolerance_digits(percent, 1)) << "% of the part's diameter)";
    out << ", finer than a machined cut can be relied on to hold (0.1 degree, 0.1% of the diameter): ";
    // (g's range is the gap between the fed orientation's safe width and the
    // next; phi's alone narrows where the safe widths change fast with phi.)
    if (tight_width)
      out << "the safe widths of orientation " << design.preferred << " and another all but tie\n";
    else
      out << "the safe widths change fast with the cut's angle\n";
  }
  if (!design.physical_disagreements.empty())
    out << "warning: under the physical rule (center of mass over the track-borne part's hull), "
        << (design.physical_disagreements.size() == 1 ? "orientation " : "orientations ")
        << orientation_list(design.physical_disagreements)
        << " would be carried across: in practice this trap does not reject "
        << (design.physical_disagreements.size() == 1 ? "it" : "them") << "\n";
  return out.str();
}

}  // namespace partfeed
