// guillotine_trap: a cut across a vibratory-bowl track that lets the part
// pass in one stable orientation and drops it in every other (MODEL.md
// section 4, seed 003).

#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "common/analyze.h"
#include "common/atomic_file.h"
#include "common/cli.h"
#include "common/load.h"
#include "common/part_options.h"
#include "common/parallel.h"
#include "partfeed/errors.h"
#include "partfeed/guillotine_trap.h"
#include "partfeed/push_function.h"
#include "partfeed/safe_function.h"
#include "partfeed/trap_drawing.h"
#include "partfeed/trap_report.h"

namespace {

using namespace partfeed;

struct Job {
  Part part;
  std::optional<Push_function> push;
  std::optional<Safe_function> safe;
  Trap_design design;
};

}  // namespace

int main(int argc, char** argv) {
  using namespace partfeed::cli;
  return run_guarded("guillotine_trap", [&]() -> int {
    CLI::App app{
        "guillotine_trap: a guillotine trap for a vibratory-bowl track, a cut between two parallel lines at angle phi\n"
        "to the travel direction and g apart, that lets the part pass in one stable orientation and drops it in\n"
        "every other, with the ranges of phi and g over which it still does.\n"
        "Track frame: parts travel toward +x, the wall is y = 0, the track y > 0; angles counter-clockwise from +x.\n"
        "Exit status: 0 trap designed, 1 no trap exists (for some part), 2 bad input or usage."};
    Part_options common;
    add_part_options(app, common);
    const auto& files = common.files;
    const bool& analyze = common.analyze;
    const double& symmetry_tolerance = common.symmetry_tolerance;
    Trap_options options;
    app.add_option("--orientation", options.orientation,
                   "Stable orientation to feed (1-based, as --analyze numbers them); default: the most probable one "
                   "that a trap can feed")
        ->check(CLI::Validator(
            [](std::string& text) -> std::string {
              std::istringstream in(text);
              long value = 0;
              in >> value;
              const bool number = in && (in >> std::ws).eof();
              return number && value >= 1 ? ""
                                          : "must be a stable orientation's index, 1 or more (as --analyze numbers them), "
                                            "not " + text;
            },
            "J >= 1"));
    app.add_flag("--gap", options.gap_only, "Only phi = 90 degrees: a gap trap (Berretty et al.)");
    const CLI::Validator trap_angle(
        [](std::string& text) -> std::string {
          std::istringstream in(text);
          double value = 0;
          in >> value;
          const bool number = in && (in >> std::ws).eof();
          return number && std::isfinite(value) && value >= 0 && value < 90
                     ? ""
                     : "must be a number of degrees in [0, 90), not " + text;
        },
        "DEG in [0, 90)");
    app.add_option("--min-trap-angle", options.min_trap_angle_degrees,
                   "Keep phi within [DEG, 180 - DEG] (default 10; 0: any angle in (0, 180))")
        ->check(trap_angle);
    std::string svg_file;
    app.add_option("--svg", svg_file,
                   "Also draw the track with the cut and the part in each stable orientation, and F_safe with the "
                   "orientations marked, as SVG (one part file; no file when no trap exists)");
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      std::cout << app.help();
      return design_found;
    } catch (const CLI::ParseError& e) {
      std::cerr << "guillotine_trap: " << e.what() << " (see --help)\n";
      return bad_input;
    }
    const Output_format output = common.output();
    if (refuses_svg("guillotine_trap", svg_file, common)) return bad_input;
    if (refuses_design_options("guillotine_trap", app, common)) return bad_input;
    if (analyze) return analyze_parts(files, output, symmetry_tolerance);

    std::vector<Job> jobs;
    for (const auto& file : files) jobs.push_back({load_part_reporting_warnings(file), std::nullopt, std::nullopt, {}});
    // Options are checked against every part before any trap is designed.
    run_in_parallel(jobs.size(), [&](std::size_t i) {
      Job& job = jobs[i];
      job.push.emplace(job.part, symmetry_tolerance);
      // The one option check that needs the part (the option parser checks
      // the rest; design_guillotine_trap validates again), worded for the
      // command line and naming the part, since there may be several.
      if (static_cast<std::size_t>(options.orientation) > job.push->size())
        throw Invalid_option("--orientation " + std::to_string(options.orientation) + ": the stable orientations of " +
                             job.part.name() + " are numbered 1 to " + std::to_string(job.push->size()));
    });
    // (A part beyond the design's or the drawing's limits is named, since
    // there may be several.)
    run_in_parallel(jobs.size(), [&](std::size_t i) {
      Job& job = jobs[i];
      try {
        job.safe.emplace(job.part);
        job.design = design_guillotine_trap(job.part, *job.push, *job.safe, options);
      } catch (const Limit_exceeded& e) {
        throw Limit_exceeded(files[i] + ": " + e.what());
      }
    });

    // Written before the result is printed, so that a failed write leaves
    // neither a file nor a result that seems to go with one. No trap: no file.
    if (!svg_file.empty() && jobs.front().design.status == Trap_status::designed) {
      const Job& job = jobs.front();
      std::string drawing;
      try {
        drawing = trap_design_svg(job.part, *job.safe, job.design);
      } catch (const Limit_exceeded& e) {
        throw Limit_exceeded(files.front() + ": " + e.what());
      }
      write_file_atomically(svg_file, drawing);
    }

    int status = design_found;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      const Job& job = jobs[i];
      if (output == Output_format::json) {
        std::cout << trap_design_json(job.part, *job.push, job.design, options) << "\n";
      } else {
        if (i > 0) std::cout << "\n";
        std::cout << trap_design_text(job.part, *job.push, job.design, options);
      }
      if (job.design.status != Trap_status::designed) status = no_design;
    }
    return status;
  });
}
