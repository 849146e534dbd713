#include "common/part_options.h"

#include <iostream>

#include "common/atomic_file.h"

namespace partfeed::cli {

namespace {

constexpr const char* files_option = "PART";
constexpr const char* analyze_option = "--analyze";
constexpr const char* symmetry_option = "--symmetry-tolerance";
constexpr const char* format_option = "--format";

}  // namespace

void add_part_options(CLI::App& app, Part_options& options) {
  app.add_option(files_option, options.files, "Part files (JSON or WKT); several give one result per part, in order")
      ->required();
  app.add_flag(analyze_option, options.analyze,
               "Print the part analysis (hull, stable orientations, symmetry) instead of a design; takes no "
               "design option");
  app.add_option(symmetry_option, options.symmetry_tolerance,
                 "Degrees within which the push function counts as symmetric (default 0.01)")
      ->check(CLI::Range(0.0, 0.999));
  app.add_option(format_option, options.format, "Output format: text or json (JSON Lines for several parts)")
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

bool refuses_design_options(const std::string& program, const CLI::App& app, const Part_options& options) {
  if (!options.analyze) return false;
  for (const CLI::Option* option : app.get_options()) {
    const std::string name = option->get_name();
    const bool analysis_option =
        name == files_option || name == analyze_option || name == symmetry_option || name == format_option;
    if (option->count() == 0 || analysis_option || name == "--help") continue;
    std::cerr << program << ": " << name << " is a design option; --analyze prints the part analysis and designs "
              << "nothing (see --help)\n";
    return true;
  }
  return false;
}

}  // namespace partfeed::cli
