// Times the core pipeline on large outlines, stage by stage: parsing part JSON
// text, constructing a Part (limits, cleaning, simplicity, area, centroid,
// hull, center-of-mass check), the convex hull alone, and the push function.
// Prints a Markdown table of medians and a fitted growth exponent per stage
// (docs/PERFORMANCE.md keeps the latest one).
//
// The outlines are generated in memory as JSON text, with the same recipes as
// scripts/generate_parts.py: a polygonal ellipse with exact decimal
// coordinates (nearly convex: most vertices are on the hull, the worst case
// for the push function) and a random star-shaped polygon with integer
// coordinates (non-convex, a small hull).
//
// Usage: bench_core [--quick] [--shape ellipse|star] [--size N] [--repetitions R]
//   --quick        sizes 10^2 and 10^3, one repetition: a smoke run for ctest.
//   --shape, --size, --repetitions  one outline only, e.g. under a profiler.


#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <exception>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#ifdef __linux__
#include <sched.h>
#endif

#include "bench_outlines.h"
#include "bench_report.h"
#include "machine.h"
#include "median_timing.h"
#include "partfeed/convex_hull.h"
#include "partfeed/errors.h"
#include "partfeed/part.h"
#include "partfeed/part_reader.h"
#include "partfeed/push_function.h"

#ifndef PARTFEED_BUILD_TYPE
#define PARTFEED_BUILD_TYPE "unknown"
#endif

namespace {

using partfeed::bench::Outline;


// Keeps the optimiser from dropping work whose result is otherwise unused.
volatile std::size_t sink = 0;

// ---------------------------------------------------------------- timing

// The timed stages, in table order.
enum Stage : std::size_t { parse_stage, part_stage, hull_stage, push_stage, stage_count };

struct Result {
  std::string shape;
  std::size_t size = 0;
  std::size_t hull_size = 0;
  std::size_t stable_count = 0;
  int symmetry_order = 1;
  double seconds[stage_count] = {};  // medians
  double total() const { return seconds[parse_stage] + seconds[part_stage] + seconds[push_stage]; }  // the hull is inside Part
};

partfeed::bench::Timing_totals totals;

double median_seconds(int repetitions, const std::function<void()>& prepare, const std::function<void()>& timed) {
  return partfeed::bench::median_seconds(totals, repetitions, prepare, timed);
}

Result measure(const Outline& outline, int repetitions) {
  Result result;
  result.shape = outline.shape;
  result.size = outline.size;

  // Each stage's previous result is destroyed in `prepare`, off the clock.
  partfeed::Part_description description;
  result.seconds[parse_stage] = median_seconds(
      repetitions, [&] { description = partfeed::Part_description(); },
      [&] {
        description = partfeed::parse_part_json(outline.json, outline.shape + ".json");
        sink = sink + description.vertices.size();
      });
  if (description.vertices.size() != outline.size) throw std::logic_error(outline.shape + ": vertices lost in parsing");

  std::vector<partfeed::Rational_point> input;
  std::optional<partfeed::Part> part;
  result.seconds[part_stage] = median_seconds(
      repetitions, [&] { input = description.vertices; part.reset(); },
      [&] {
        part.emplace(std::move(input), description.center_of_mass, description.name);
        sink = sink + part->hull().size();
      });

  std::vector<partfeed::Rational_point> hull;
  result.seconds[hull_stage] = median_seconds(
      repetitions, [&] { hull = {}; },
      [&] {
        hull = partfeed::convex_hull(description.vertices);
        sink = sink + hull.size();
      });

  std::optional<partfeed::Push_function> push;
  result.seconds[push_stage] = median_seconds(
      repetitions, [&] { push.reset(); },
      [&] {
        push.emplace(*part);
        sink = sink + push->size();
      });

  result.hull_size = part->hull().size();
  result.stable_count = push->size();
  result.symmetry_order = push->symmetry_order();
  return result;
}

// Least-squares slope of log(time) against log(size): t ~ n^slope.
double growth_exponent(const std::vector<Result>& results, const std::string& shape, std::size_t stage) {
  std::vector<double> sizes, seconds;
  for (const auto& r : results) {
    if (r.shape != shape) continue;
    sizes.push_back(static_cast<double>(r.size));
    seconds.push_back(stage < stage_count ? r.seconds[stage] : r.total());
  }
  return partfeed::bench::growth_exponent(sizes, seconds);
}

// ---------------------------------------------------------------- machine

using partfeed::bench::available_cpus;
using partfeed::bench::compiler;
using partfeed::bench::cpu_model;
using partfeed::bench::load_average;
using partfeed::bench::utc_date;

// ---------------------------------------------------------------- output

using partfeed::bench::milliseconds;
using partfeed::bench::power_of_ten;

std::string exponent_text(double exponent) { return partfeed::bench::fixed(exponent, 2); }

void print_report(const std::vector<Result>& results, const std::vector<std::size_t>& sizes,
                  const std::vector<int>& repetitions, const std::string& command, const std::string& load_before) {
  std::ostream& out = std::cout;
  out << "## Core: loading and analysis\n\n";
  out << "- Machine: " << cpu_model() << ", " << available_cpus() << " CPUs (one thread used); load average "
      << load_before << " before the run, " << load_average() << " after\n";
  out << "- Compiler: " << compiler() << "; build type " << PARTFEED_BUILD_TYPE
#ifdef NDEBUG
      << " (NDEBUG)\n";
#else
      << " (assertions on)\n";
#endif
  out << "- Date: " << utc_date() << "\n";
  out << "- Command: `" << command << "`\n";
  out << "- Median of ";
  for (std::size_t i = 0; i < sizes.size(); ++i)
    out << (i ? ", " : "") << repetitions[i] << " run" << (repetitions[i] == 1 ? "" : "s") << " at "
        << power_of_ten(sizes[i]);
  out << " vertices; wall-clock times in milliseconds.\n";
  if (totals.machine_was_busy()) {
    char text[160];
    std::snprintf(text, sizeof(text),
                  "- **Busy machine**: the timed runs took %.0f%% more wall-clock time than processor time; "
                  "the figures are inflated.\n",
                  totals.excess_percent());
    out << text;
  }
  out << "\n";

  out << "Stages: *parse JSON* is `parse_part_json` on the file's text; *Part* is the `Part` constructor (limits, "
         "cleaning, simplicity, area and centroid, hull, center-of-mass check); *convex_hull* is the hull alone, "
         "also included in *Part*; *Push_function* is its constructor. *Load + analyse* = parse JSON + Part + "
         "Push_function. The growth exponent is the least-squares slope of log time against log vertices.\n\n";

  out << "| outline | vertices | hull | stable | parse JSON | Part | convex_hull | Push_function | load + analyse |\n";
  out << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::vector<std::string> shapes;
  for (const auto& r : results)
    if (std::find(shapes.begin(), shapes.end(), r.shape) == shapes.end()) shapes.push_back(r.shape);
  for (const auto& shape : shapes) {
    for (const auto& r : results) {
      if (r.shape != shape) continue;
      out << "| " << r.shape << " | " << power_of_ten(r.size) << " | " << r.hull_size << " | " << r.stable_count;
      if (r.symmetry_order > 1) out << " (" << r.symmetry_order << "-fold)";
      out << " | ";
      for (std::size_t s = 0; s < stage_count; ++s) out << milliseconds(r.seconds[s]) << " | ";
      out << milliseconds(r.total()) << " |\n";
    }
    out << "| " << shape << " | *growth exponent* | | | ";
    for (std::size_t s = 0; s <= stage_count; ++s) out << "*" << exponent_text(growth_exponent(results, shape, s)) << "* | ";
    out << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string only_shape;
  std::size_t only_size = 0;
  int only_repetitions = 0;
  std::string command = "bench_core";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    command += " " + arg;
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
      command += " " + std::string(argv[i + 1]);
      return argv[++i];
    };
    try {
      if (arg == "--quick") {
        quick = true;
      } else if (arg == "--shape") {
        only_shape = value();
        if (only_shape != "ellipse" && only_shape != "star") throw std::invalid_argument("--shape is ellipse or star");
      } else if (arg == "--size") {
        only_size = std::stoul(value());
        if (only_size < 3) throw std::invalid_argument("--size is at least 3");
      } else if (arg == "--repetitions") {
        only_repetitions = std::stoi(value());
        if (only_repetitions < 1) throw std::invalid_argument("--repetitions is at least 1");
      } else if (arg == "--help" || arg == "-h") {
        std::cout << "Usage: bench_core [--quick] [--shape ellipse|star] [--size N] [--repetitions R]\n"
                     "Times parsing, Part construction, convex hull and push function on polygonal ellipses and\n"
                     "random star-shaped parts of 10^2 to 10^5 vertices; prints a Markdown table.\n"
                     "  --quick          sizes 10^2 and 10^3, one repetition (a smoke run)\n"
                     "  --shape S        only ellipse or only star outlines\n"
                     "  --size N         only outlines of N vertices\n"
                     "  --repetitions R  R runs per stage instead of the default for the size\n";
        return 0;
      } else {
        throw std::invalid_argument("unknown option " + arg + " (try --help)");
      }
    } catch (const std::exception& error) {  // std::stoul's own errors too
      std::cerr << "bench_core: " << arg << ": " << error.what() << "\n";
      return 2;
    }
  }

  std::vector<std::size_t> sizes = quick ? std::vector<std::size_t>{100, 1000}
                                         : std::vector<std::size_t>{100, 1000, 10000, 100000};
  std::vector<int> repetitions = quick ? std::vector<int>{1, 1} : std::vector<int>{21, 11, 7, 5};
  if (only_size != 0) {
    const auto known = std::find(sizes.begin(), sizes.end(), only_size);
    const int default_repetitions = known != sizes.end() ? repetitions[static_cast<std::size_t>(known - sizes.begin())] : 3;
    sizes = {only_size};
    repetitions = {default_repetitions};
  }
  if (only_repetitions != 0) std::fill(repetitions.begin(), repetitions.end(), only_repetitions);

  const std::string load_before = load_average();
  try {
    std::vector<Result> results;
    const std::pair<std::string, Outline (*)(std::size_t)> makers[] = {{"ellipse", partfeed::bench::ellipse}, {"star", partfeed::bench::star}};
    for (const auto& [shape, make] : makers) {
      if (!only_shape.empty() && shape != only_shape) continue;
      for (std::size_t i = 0; i < sizes.size(); ++i) {
        const Outline outline = make(sizes[i]);
        results.push_back(measure(outline, repetitions[i]));
        std::cerr << "bench_core: " << outline.shape << " " << sizes[i] << " done\n";
      }
    }
    print_report(results, sizes, repetitions, command, load_before);
  } catch (const std::exception& error) {
    std::cerr << "bench_core: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
