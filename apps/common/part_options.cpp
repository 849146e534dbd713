#include "common/part_options.h"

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

}  // namespace partfeed::cli
