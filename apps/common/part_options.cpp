#include "common/part_options.h"

#include <iostream>

#include "common/atomic_file.h"

namespace partfeed::cli {

void add_part_options(CLI::App& app, Part_options& options) {
  app.add_option("PART", options.files, "Part files (JSON or WKT); several give one result per part, in order")
      ->required();
  app.add_flag("--analyze", options.analyze,
               "Print the part analysis (hull, stable orientations, symmetry) instead of a design");
  app.add_option("--symmetry-tolerance", options.symmetry_tolerance,
                 "Degrees within which the push function counts as symmetric (default 0.01)")
      ->check(CLI::Range(0.0, 0.999));
  app.add_option("--format", options.format, "Output format: text or json (JSON Lines for several parts)")
      ->check(CLI::IsMember({"text", "json"}));
}

bool refuses_svg(const std::string& program, const std::string& svg_file, const Part_options& options,
                 const char* tool_refusal) {
  if (svg_file.empty()) return false;
  const char* refusal = options.analyze           ? "--svg draws a design, not an analysis (--analyze)"
                        : tool_refusal              ? tool_refusal
                        : options.files.size() != 1 ? "--svg takes one part file"
                                                    : nullptr;
  if (refusal) {
    std::cerr << program << ": " << refusal << " (see --help)\n";
    return true;
  }
  check_writable(svg_file);
  return false;
}

}  // namespace partfeed::cli
