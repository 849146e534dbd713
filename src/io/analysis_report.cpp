#include "partfeed/analysis_report.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <sstream>

#include "io/number_format.h"
#include "io/table_row.h"

namespace partfeed {

namespace {

nlohmann::json exact_pair(const Rational& x, const Rational& y) { return nlohmann::json::array({x.get_str(), y.get_str()}); }

nlohmann::json point_json(const Rational_point& p) { return exact_pair(p.x, p.y); }

}  // namespace

std::string analysis_json(const Part& part, const Push_function& push) {
  nlohmann::json stable = nlohmann::json::array();
  for (const auto& s : push.stable_orientations()) {
    stable.push_back({
        {"index", s.index},
        {"contact_normal_deg", rounded_turn(s.contact_normal.degrees(), 9)},
        {"contact_normal_exact", exact_pair(s.contact_normal.x(), s.contact_normal.y())},
        {"probability", rounded(s.probability, 12)},
        {"basin_deg", {rounded(s.basin.begin().degrees(), 9), rounded(s.basin.end().degrees(), 9)}},
        {"margin_cw_deg", rounded(s.margin_cw_degrees, 9)},
        {"margin_ccw_deg", rounded(s.margin_ccw_degrees, 9)},
        // json::array: a braced pair of pairs would become an object.
        {"edge", nlohmann::json::array({point_json(s.edge_begin), point_json(s.edge_end)})},
        {"radius", rounded(s.radius, 12)},
    });
  }
  nlohmann::json hull = nlohmann::json::array();
  for (const auto& v : push.hull()) hull.push_back(point_json(v));
  nlohmann::json out = {
      {"part", part.name()},
      {"center_of_mass", point_json(part.center_of_mass())},
      {"center_of_mass_given", part.center_of_mass_given()},
      {"area", rounded(part.area().get_d(), 12)},
      {"hull", hull},
      {"stable_orientations", stable},
      {"symmetry_order", push.symmetry_order()},
      {"symmetry_exact", push.symmetry_is_exact()},
      {"symmetry_tolerance_deg", push.symmetry_tolerance_degrees()},
  };
  return out.dump();
}

std::string analysis_text(const Part& part, const Push_function& push) {
  std::ostringstream out;
  const Rational_point& c = part.center_of_mass();
  out << "part " << part.name() << ": " << part.vertices().size() << " vertices, area " << decimal(part.area().get_d(), 6)
      << "\n";
  out << "center of mass (" << decimal(c.x.get_d(), 6) << ", " << decimal(c.y.get_d(), 6) << ")"
      << (part.center_of_mass_given() ? " (given)" : " (area centroid)") << "\n";
  out << "convex hull: " << push.hull().size() << " vertices\n";
  if (push.hull().size() <= 12)
    for (const auto& v : push.hull()) out << "  (" << v.x.get_str() << ", " << v.y.get_str() << ")\n";
  out << "\nstable orientations (contact normals in the part frame, degrees counter-clockwise from +x):\n";
  out << table_row("  %5s  %12s  %25s  %11s  %9s  %s\n", "index", "normal", "basin", "probability",
                "radius", "exact normal");
  for (const auto& s : push.stable_orientations()) {
    const std::string basin =
        "[" + decimal(s.basin.begin().degrees(), 3) + ", " + decimal(s.basin.end().degrees(), 3) + ")";
    out << table_row("  %5d  %12s  %25s  %11s  %9s  %s\n", s.index,
                  decimal(s.contact_normal.degrees(), 4).c_str(), basin.c_str(), decimal(s.probability, 6).c_str(),
                  decimal(s.radius, 4).c_str(), s.contact_normal.exact_string().c_str());
  }
  out << "\nsymmetry order " << push.symmetry_order();
  if (push.symmetry_order() > 1)
    out << (push.symmetry_is_exact() ? " (exact)" : " (to within " + decimal(push.symmetry_tolerance_degrees(), 4) + " degrees)");
  out << "\n";
  return out.str();
}

}  // namespace partfeed
