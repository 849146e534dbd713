// fence_design: the shortest sequence of fences on a conveyor belt that
// leaves every part in one orientation (MODEL.md section 3).

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

#include "check_fences.h"
#include "common/analyze.h"
#include "common/atomic_file.h"
#include "common/cli.h"
#include "common/load.h"
#include "common/part_options.h"
#include "common/parallel.h"
#include "partfeed/errors.h"
#include "partfeed/fence_design.h"
#include "partfeed/fence_drawing.h"
#include "partfeed/fence_report.h"
#include "partfeed/part_reader.h"
#include "partfeed/push_function.h"

namespace {

using namespace partfeed;

struct Job {
  Part part;
  std::optional<Push_function> push;
  Fence_design design;
  std::optional<Fence_noise_result> noise;
};

}  // namespace

int main(int argc, char** argv) {
  using namespace partfeed::cli;
  return run_guarded("fence_design", [&]() -> int {
    CLI::App app{
        "fence_design: the shortest sequence of fences on a conveyor belt that leaves every part in one\n"
        "orientation (up to the part's symmetry), with each fence's tolerance and tail margin.\n"
        "Belt frame: parts travel toward +y; angles counter-clockwise from +x; fence angle f = psi - 270.\n"
        "Exit status: 0 design found, 1 no design exists (for some part), 2 bad input or usage."};
    Part_options common;
    add_part_options(app, common);
    const auto& files = common.files;
    const bool& analyze = common.analyze;
    const double& symmetry_tolerance = common.symmetry_tolerance;
    Fence_options options;
    int final_edge = 0;
    double noise_sigma = 0;
    std::size_t trials = 0;
    std::uint64_t seed = 1;
    app.add_option("--min-fence-angle", options.min_fence_angle_degrees, "Lower bound on |f| in degrees (default 0, open)")
        ->check(CLI::Range(0.0, 90.0));
    app.add_option("--max-fence-angle", options.max_fence_angle_degrees, "Upper bound on |f| in degrees (default 90, open)")
        ->check(CLI::Range(0.0, 90.0));
    app.add_option("--fence-friction", options.fence_friction, "Part-fence friction coefficient mu: |f| > atan(mu)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--final-edge", final_edge, "Stable orientation (1-based, see --analyze) that ends against the last fence")
        ->check(CLI::PositiveNumber);
    app.add_flag("--unconstrained", options.unconstrained, "Any push direction: a push plan for a robot pusher (no belt, no tails)");
    app.add_option("--tail-lag", options.tail_lag_degrees,
                   "Degrees short of parallel at which tails release the part; every tolerance and tail margin exceeds it")
        ->check(CLI::Range(0.0, 90.0));
    app.add_option("--min-tolerance", options.min_tolerance_degrees,
                   "Shortest design whose every tolerance and tail margin exceeds this many degrees")
        ->check(CLI::Range(0.0, 180.0));
    app.add_option("--max-fences", options.max_fences,
                       "Search depth limit (default: 2N + 2 for a part with N stable orientations, at least 64)")
            ->check(CLI::Range(1, 100000));
    auto* noise_option = app.add_option("--noise-deg", noise_sigma, "Monte Carlo: normal fence-angle error, degrees (with --trials)")
                             ->check(CLI::PositiveNumber);
    auto* trials_option =
        app.add_option("--trials", trials, "Monte Carlo trials per part")->check(CLI::Range(1, 100000000));
    app.add_option("--seed", seed, "Monte Carlo seed (default 1)");
    std::string svg_file;
    double belt_width = 0;
    auto* svg_option = app.add_option(
        "--svg", svg_file, "Also draw the design to scale on its belt, with r and F beside it, as SVG (one part file)");
    const CLI::Validator positive_length(
        [](std::string& text) -> std::string {
          std::istringstream in(text);
          double value = 0;
          in >> value;
          const bool number = in && (in >> std::ws).eof();
          return number && std::isfinite(value) && value > 0 ? "" : "must be a positive number of part units, not " + text;
        },
        "POSITIVE");
    app.add_option("--belt-width", belt_width, "Belt width for --svg, in part units (default: about 3 part diameters)")
        ->check(positive_length)
        ->needs(svg_option);
    std::string check_angles;
    auto* check_option = app.add_option("--check", check_angles,
                                        "Verify given fences instead of designing: fence angles f in degrees, comma-separated, "
                                        "in the order the part meets them (push directions with --unconstrained); "
                                        "exit 0 if they orient the part, 1 if not");
    check_option->excludes(svg_option);
    noise_option->needs(trials_option);
    trials_option->needs(noise_option);
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      std::cout << app.help();
      return design_found;
    } catch (const CLI::ParseError& e) {
      std::cerr << "fence_design: " << e.what() << " (see --help)\n";
      return bad_input;
    }
    const Output_format output = common.output();
    const char* push_plan_refusal =
        options.unconstrained ? "--svg draws fences on a belt; a push plan (--unconstrained) has none" : nullptr;
    if (refuses_svg("fence_design", svg_file, common, push_plan_refusal)) return bad_input;
    if (refuses_design_options("fence_design", app, common)) return bad_input;
    if (analyze) return analyze_parts(files, output, symmetry_tolerance);
    if (final_edge > 0) options.final_edge = final_edge;
    options.validate();
    if (!check_angles.empty()) return check_fences(files, check_angles, options, output, symmetry_tolerance);

    std::vector<Job> jobs;
    for (const auto& file : files) jobs.push_back({load_part_reporting_warnings(file), std::nullopt, {}, std::nullopt});
    if (belt_width > 0 && belt_width <= jobs.front().part.diameter()) {
      std::ostringstream message;
      message << "--belt-width " << belt_width << " is not wider than the part, whose diameter is "
              << jobs.front().part.diameter();
      throw Invalid_option(message.str());
    }
    run_in_parallel(jobs.size(), [&](std::size_t i) {
      Job& job = jobs[i];
      job.push.emplace(job.part, symmetry_tolerance);
      job.design = design_fences(*job.push, options);
      if (trials > 0) job.noise = simulate_fence_noise(*job.push, job.design, options, noise_sigma, trials, seed);
    });

    // Written before the result is printed, so that a failed write leaves
    // neither a file nor a result that seems to go with one. No design: no file.
    if (!svg_file.empty() && jobs.front().design.status == Fence_design::Status::designed) {
      const Job& job = jobs.front();
      Fence_drawing_options drawing;
      drawing.belt_width = belt_width;
      const Fence_layout layout = fence_layout(job.part, *job.push, job.design, drawing);
      if (!layout.fits) {
        std::cerr << "fence_design: warning: a belt " << layout.belt_width << " wide is too narrow for this design";
        if (layout.narrowest_fitting_belt > 0) std::cerr << "; it needs about " << layout.narrowest_fitting_belt;
        std::cerr << " (the drawing marks the fences that do not fit)\n";
      }
      write_file_atomically(svg_file, fence_design_svg(job.part, *job.push, job.design, drawing));
    }

    int status = design_found;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      const Job& job = jobs[i];
      if (output == Output_format::json) {
        std::cout << fence_design_json(job.part, *job.push, job.design, job.noise, noise_sigma) << "\n";
      } else {
        if (i > 0) std::cout << "\n";
        std::cout << fence_design_text(job.part, *job.push, job.design, job.noise, noise_sigma);
      }
      if (job.design.status != Fence_design::Status::designed) status = no_design;
    }
    return status;
  });
}
