#pragma once
// The options both tools take the same way: the part files, --analyze,
// --symmetry-tolerance and --format.

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "common/analyze.h"
#include "partfeed/push_function.h"

namespace partfeed::cli {

struct Part_options {
  std::vector<std::string> files;
  bool analyze = false;
  std::string format = "text";
  double symmetry_tolerance = default_symmetry_tolerance_degrees;

  Output_format output() const { return format == "json" ? Output_format::json : Output_format::text; }
};

// Adds PART..., --analyze, --symmetry-tolerance and --format to `app`,
// bound to `options` (which must outlive the parse).
void add_part_options(CLI::App& app, Part_options& options);

}  // namespace partfeed::cli
