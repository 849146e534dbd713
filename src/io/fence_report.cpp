#include "partfeed/fence_report.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <sstream>

#include "io/number_format.h"
#include "io/table_row.h"

namespace partfeed {

std::string fence_design_json(const Part& part, const Push_function& push, const Fence_design& design,
                              const std::optional<Fence_noise_result>& noise, double noise_sigma_degrees) {
  nlohmann::json out;
  out["part"] = part.name();
  const bool designed = design.status == Fence_design::Status::designed;
  out["status"] = designed ? "designed" : "no_design";
  nlohmann::json fences = nlohmann::json::array();
  for (const Fence& f : design.fences) {
    nlohmann::json fence = {
        {"index", f.index},
        {"push_direction_deg", rounded_turn(f.push_direction_degrees, 6)},
        {"wall", wall_name(f.wall)},
        {"fence_angle_deg", rounded(f.fence_angle_degrees, 6)},
        {"tolerance_deg", rounded(f.tolerance_degrees, 6)},
        {"admissible_push_direction_deg", {rounded(f.admissible_low_degrees, 6), rounded(f.admissible_high_degrees, 6)}},
        {"push_direction_exact", nlohmann::json::array({f.push_direction.x().get_str(), f.push_direction.y().get_str()})},
        {"resting_orientations", f.resting_orientations},
    };
    if (f.wall == Wall::none)
      fence["tail_margin_deg"] = nullptr;
    else
      fence["tail_margin_deg"] = rounded(f.tail_margin_degrees, 6);
    fences.push_back(fence);
  }
  out["fences"] = fences;
  if (designed) {
    out["final"] = {
        {"orientation", design.final_orientation},
        {"contact_normal_deg", rounded_turn(design.final_contact_normal.degrees(), 6)},
        {"symmetry_order", design.symmetry_order},
        {"equivalent_orientations", design.verification.final_orientations},
    };
    out["smallest_margin_deg"] = rounded(design.smallest_margin_degrees, 6);
    out["verified"] = design.verification.passed;
    out["verification"] = design.verification.message;
  } else {
    out["final"] = nullptr;
    out["verified"] = false;
    out["reason"] = design.reason;
  }
  out["stable_orientation_count"] = push.size();
  if (noise) {
    out["noise"] = {{"sigma_deg", noise_sigma_degrees},
                    {"trials", noise->trials},
                    {"oriented", noise->oriented},
                    {"share", rounded(noise->share(), 6)}};
  }
  return out.dump();
}

std::string fence_design_text(const Part& part, const Push_function& push, const Fence_design& design,
                              const std::optional<Fence_noise_result>& noise, double noise_sigma_degrees) {
  std::ostringstream out;
  out << "part " << part.name() << ": " << push.size() << " stable orientations, symmetry order "
      << push.symmetry_order() << "\n";
  if (design.status != Fence_design::Status::designed) {
    out << "no design: " << design.reason << "\n";
    return out.str();
  }
  const bool push_plan = !design.fences.empty() && design.fences.front().wall == Wall::none;
  const char* unit = push_plan ? (design.fences.size() == 1 ? " push" : " pushes") : (design.fences.size() == 1 ? " fence" : " fences");
  out << (push_plan ? "push plan: " : "fence design: ") << design.fences.size() << unit << ", the fewest possible\n\n";
  if (push_plan) {
    out << table_row("  %5s  %14s  %12s  %s\n", "push", "direction", "tolerance", "resting orientations");
    for (const Fence& f : design.fences) {
      out << table_row("  %5d  %14s  %12s  %s\n", f.index, decimal(f.push_direction_degrees, 3).c_str(),
                    ("+-" + decimal(f.tolerance_degrees, 3)).c_str(), orientation_list(f.resting_orientations).c_str());
    }
  } else {
    out << table_row("  %5s  %5s  %13s  %14s  %11s  %11s  %s\n", "fence", "wall", "fence angle f",
                  "push direction", "tolerance", "tail margin", "resting orientations");
    for (const Fence& f : design.fences) {
      out << table_row("  %5d  %5s  %13s  %14s  %11s  %11s  %s\n", f.index, wall_name(f.wall),
                    decimal(f.fence_angle_degrees, 3).c_str(), decimal(f.push_direction_degrees, 3).c_str(),
                    ("+-" + decimal(f.tolerance_degrees, 3)).c_str(), decimal(f.tail_margin_degrees, 3).c_str(),
                    orientation_list(f.resting_orientations).c_str());
    }
  }
  out << "\nparts leave resting on orientation " << design.final_orientation << " (contact normal "
      << decimal(design.final_contact_normal.degrees(), 3) << " degrees in the part frame)";
  if (!push_plan) out << " against the " << wall_name(design.fences.back().wall) << " wall's tail";
  out << "\nequivalent final orientations: " << design.verification.final_orientations.size() << " of "
      << design.symmetry_order << " (" << orientation_list(design.verification.final_orientations) << ")\n";
  out << "smallest tolerance or tail margin: " << decimal(design.smallest_margin_degrees, 3) << " degrees\n";
  out << "verified: " << design.verification.message << "\n";
  if (noise)
    out << "fence-angle noise of " << noise_sigma_degrees << " degrees: " << noise->oriented << " of " << noise->trials
        << " parts (" << decimal(100.0 * noise->share(), 2) << "%) end in the designed orientation\n";
  return out.str();
}

std::string fence_check_json(const Part& part, const std::vector<Fence>& fences, const Fence_verification& verification) {
  nlohmann::json list = nlohmann::json::array();
  for (const Fence& f : fences)
    list.push_back({{"index", f.index},
                    {"push_direction_deg", rounded_turn(f.push_direction_degrees, 6)},
                    {"wall", wall_name(f.wall)},
                    {"fence_angle_deg", rounded(f.fence_angle_degrees, 6)}});
  nlohmann::json out = {{"part", part.name()},
                        {"status", verification.passed ? "orients" : "fails"},
                        {"fences", list},
                        {"verification", verification.message}};
  out["final_orientations"] = verification.final_orientations;
  return out.dump();
}

std::string fence_check_text(const Part& part, const std::vector<Fence>& fences, const Fence_verification& verification) {
  std::ostringstream out;
  out << "part " << part.name() << ": checking " << fences.size() << (fences.size() == 1 ? " fence" : " fences")
      << " set exactly at\n";
  for (const Fence& f : fences)
    out << "  fence " << f.index << ": " << wall_name(f.wall) << " wall, f = " << decimal(f.fence_angle_degrees, 3)
        << ", push direction " << decimal(f.push_direction_degrees, 3) << "\n";
  out << (verification.passed ? "orients: " : "fails: ") << verification.message << "\n";
  return out.str();
}

}  // namespace partfeed
