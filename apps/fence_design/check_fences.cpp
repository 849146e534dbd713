#include "check_fences.h"

#include <iostream>
#include <sstream>

#include "common/cli.h"
#include "common/load.h"
#include "partfeed/errors.h"
#include "partfeed/fence_report.h"
#include "partfeed/part_reader.h"
#include "partfeed/push_function.h"

namespace partfeed::cli {

namespace {

std::vector<Direction> push_directions(const std::string& angles, bool push_plan) {
  std::vector<Direction> directions;
  std::istringstream in(angles);
  for (std::string item; std::getline(in, item, ',');) {
    Rational f;
    try {
      f = parse_rational(item);
    } catch (const Error& e) {
      throw Invalid_option("--check: " + std::string(e.what()));
    }
    if (!push_plan && (f <= -90 || f >= 90 || f == 0))
      throw Invalid_option("--check: fence angle " + item + " is not in (-90, 0) or (0, 90) degrees");
    directions.push_back(Direction::from_degrees(push_plan ? f : Rational(f + 270)));
  }
  if (directions.empty()) throw Invalid_option("--check needs at least one fence angle");
  return directions;
}

}  // namespace

int check_fences(const std::vector<std::string>& files, const std::string& angles, const Fence_options& options,
                 Output_format format, double symmetry_tolerance_degrees) {
  const std::vector<Fence> fences = fences_at(push_directions(angles, options.unconstrained), options.unconstrained);
  std::vector<Part> parts;
  for (const auto& file : files) parts.push_back(load_part_reporting_warnings(file));
  int status = design_found;
  bool first = true;
  for (const auto& part : parts) {
    const Push_function push(part, symmetry_tolerance_degrees);
    const Fence_verification verification = verify_fence_design(push, fences, options);
    if (format == Output_format::json) {
      std::cout << fence_check_json(part, fences, verification) << "\n";
    } else {
      if (!first) std::cout << "\n";
      std::cout << fence_check_text(part, fences, verification);
    }
    if (!verification.passed) status = no_design;
    first = false;
  }
  return status;
}

}  // namespace partfeed::cli
