// fence_design: the shortest sequence of fences on a conveyor belt that
// leaves every part in one orientation (MODEL.md section 3).

#include <CLI/CLI.hpp>

#include <iostream>
#include <optional>

#include "common/analyze.h"
#include "common/cli.h"
#include "common/parallel.h"
#include "partfeed/fence_design.h"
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
    std::vector<std::string> files;
    bool analyze = false;
    std::string format = "text";
    Fence_options options;
    int final_edge = 0;
    double noise_sigma = 0;
    std::size_t trials = 0;
    std::uint64_t seed = 1;
    app.add_option("PART", files, "Part files (JSON or WKT); several give one result per part, in order")->required();
    app.add_flag("--analyze", analyze, "Print the part analysis (hull, stable orientations, symmetry) instead of a design");
    app.add_option("--format", format, "Output format: text or json (JSON Lines for several parts)")
        ->check(CLI::IsMember({"text", "json"}));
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
    app.add_option("--max-fences", options.max_fences, "Search depth limit")->check(CLI::Range(1, 100000));
    auto* noise_option = app.add_option("--noise-deg", noise_sigma, "Monte Carlo: normal fence-angle error, degrees (with --trials)")
                             ->check(CLI::PositiveNumber);
    auto* trials_option =
        app.add_option("--trials", trials, "Monte Carlo trials per part")->check(CLI::Range(1, 100000000));
    app.add_option("--seed", seed, "Monte Carlo seed (default 1)");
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
    const Output_format output = format == "json" ? Output_format::json : Output_format::text;
    if (analyze) return analyze_parts(files, output);
    if (final_edge > 0) options.final_edge = final_edge;
    options.validate();

    std::vector<Job> jobs;
    for (const auto& file : files) jobs.push_back({load_part(file), std::nullopt, {}, std::nullopt});
    run_in_parallel(jobs.size(), [&](std::size_t i) {
      Job& job = jobs[i];
      job.push.emplace(job.part);
      job.design = design_fences(*job.push, options);
      if (trials > 0) job.noise = simulate_fence_noise(*job.push, job.design, options, noise_sigma, trials, seed);
    });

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
