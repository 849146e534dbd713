// guillotine_trap: the part analysis a trap design starts from. Trap design
// itself (issue 4) is not built yet; the tool says so instead of guessing.

#include <CLI/CLI.hpp>

#include <iostream>

#include "common/analyze.h"
#include "common/cli.h"
#include "partfeed/push_function.h"

int main(int argc, char** argv) {
  using namespace partfeed::cli;
  return run_guarded("guillotine_trap", [&]() -> int {
    CLI::App app{"guillotine_trap: designs a guillotine trap for a vibratory-bowl track.\n"
                 "Exit status: 0 success, 1 no trap exists, 2 bad input or usage."};
    std::vector<std::string> files;
    bool analyze = false;
    std::string format = "text";
    app.add_option("PART", files, "Part files (JSON or WKT)")->required();
    app.add_flag("--analyze", analyze, "Print the part analysis: hull, stable orientations, symmetry");
    double symmetry_tolerance = partfeed::default_symmetry_tolerance_degrees;
    app.add_option("--symmetry-tolerance", symmetry_tolerance,
                   "Degrees within which the push function counts as symmetric (default 0.01)")
        ->check(CLI::Range(0.0, 0.999));
    app.add_option("--format", format, "Output format")->check(CLI::IsMember({"text", "json"}));
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      std::cout << app.help();
      return design_found;
    } catch (const CLI::ParseError& e) {
      std::cerr << "guillotine_trap: " << e.what() << " (see --help)\n";
      return bad_input;
    }
    if (!analyze) {
      std::cerr << "guillotine_trap: trap design is not available in this version; use --analyze\n";
      return bad_input;
    }
    return analyze_parts(files, format == "json" ? Output_format::json : Output_format::text, symmetry_tolerance);
  });
}
