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

// Whether the tool must refuse --svg FILE: it draws one design, so not with
// --analyze or several part files, nor for `tool_refusal` (the tool's own
// reason, or nullptr). A refusal is printed as "PROGRAM: REASON (see
// --help)". Otherwise FILE is checked to be writable (check_writable throws
// if not), before any design work: a bad path should not cost one.
bool refuses_svg(const std::string& program, const std::string& svg_file, const Part_options& options,
                 const char* tool_refusal = nullptr);

// Whether the tool must refuse options given with --analyze: it prints the
// part analysis and designs nothing, so a design option (any but those
// add_part_options adds, and --help) would be ignored without a word. The
// refusal names the first such option, as refuses_svg prints it.
bool refuses_design_options(const std::string& program, const CLI::App& app, const Part_options& options);

}  // namespace partfeed::cli
