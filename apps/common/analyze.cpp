#include "common/analyze.h"

#include <iostream>

#include "common/cli.h"
#include "common/load.h"
#include "partfeed/analysis_report.h"
#include "partfeed/push_function.h"

namespace partfeed::cli {

int analyze_parts(const std::vector<std::string>& files, Output_format format, double symmetry_tolerance_degrees) {
  std::vector<Part> parts;
  parts.reserve(files.size());
  for (const auto& file : files) parts.push_back(load_part_reporting_warnings(file));
  bool first = true;
  for (const auto& part : parts) {
    const Push_function push(part, symmetry_tolerance_degrees);
    if (format == Output_format::json) {
      std::cout << analysis_json(part, push) << "\n";
    } else {
      if (!first) std::cout << "\n";
      std::cout << analysis_text(part, push);
    }
    first = false;
  }
  return design_found;
}

}  // namespace partfeed::cli
