// Times fence design, `partfeed::design_fences(push)` with default options, on
// three workloads, and prints a Markdown section (docs/PERFORMANCE.md keeps
// the latest one):
//
//   1. seed 000's example part (data/parts/seed000_example.json), for which the
//      seed reports 0.75 s on an Intel 486DX4-100;
//   2. a seeded suite of random parts with 2 to 7 stable edges, like the
//      seed's own experiment (31 random parts, mean 1.25 s on the 486);
//   3. near-regular polygons with N = 10 ... 1000 stable edges, for the growth
//      of the design time with N (least-squares exponent, Eigen).
//
// The Push_function is built outside the timed region; its construction (and
// the Part's) is timed separately as "analysis". Times are medians of
// wall-clock time on one thread.
//
// Every design first runs once in a forked child process (POSIX): a design
// still running after --timeout seconds is killed, reported as such, and the
// larger sizes of its table column are skipped. A design that reaches the
// search's depth limit (Fence_options::max_fences) throws
// partfeed::Limit_exceeded; it is reported as "depth limit". The growth table
// has a second column with max_fences = 1000 for the sizes that hit the limit.
//
// Usage: bench_fence [--quick] [--example] [--suite] [--stable N] [--max-fences M]
//                    [--repetitions R] [--timeout S] [--jitter J] [--no-guard]
//                    [--part FILE]
//   --quick        a smoke run for ctest: few parts, small N, one repetition.
//   --example, --suite, --stable N   the example part, the random suite, or
//                  one near-regular polygon, only; prints one line (for a
//                  profiler, or to compare two builds back to back; with
//                  --no-guard the designs run in this process).


#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#define BENCH_FENCE_CAN_FORK 1
#include <poll.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#else
#define BENCH_FENCE_CAN_FORK 0
#endif

#ifdef __linux__
#include <sched.h>
#endif

#include "bench_report.h"
#include "machine.h"
#include "median_timing.h"
#include "partfeed/errors.h"
#include "partfeed/fence_design.h"
#include "partfeed/part.h"
#include "partfeed/part_reader.h"
#include "partfeed/push_function.h"

#ifndef PARTFEED_BUILD_TYPE
#define PARTFEED_BUILD_TYPE "unknown"
#endif
#ifndef PARTFEED_DATA_DIR
#define PARTFEED_DATA_DIR "data"
#endif

namespace {

using Clock = std::chrono::steady_clock;
using Rng = std::mt19937_64;
using partfeed::Rational;
using partfeed::Rational_point;

constexpr double pi = 3.14159265358979323846;
// The growth table's fixed depth limit (the library's default grows with N).
constexpr std::size_t standard_max_fences = 64;

volatile std::size_t sink = 0;

// ---------------------------------------------------------------- random numbers

// From raw 64-bit draws only (std::uniform_*_distribution are
// implementation-defined), so a seed gives the same parts everywhere libm's
// cos and sin agree.
std::uint64_t below(Rng& rng, std::uint64_t n) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t draw;
  do draw = rng();
  while (draw >= limit);
  return draw % n;
}

double unit(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

Rational_point integer_point(double x, double y) {
  return {Rational(static_cast<long>(std::llround(x))), Rational(static_cast<long>(std::llround(y)))};
}

// ---------------------------------------------------------------- parts

struct Bench_part {
  std::string name;
  std::vector<Rational_point> outline;
  std::optional<Rational_point> center_of_mass;
};

// Analysed part: the Part and Push_function, and how long building them took.
struct Analysed {
  std::optional<partfeed::Part> part;
  std::optional<partfeed::Push_function> push;
  double analysis_seconds = 0;  // median of Part + Push_function construction
};

double median(const std::vector<double>& values) {
  return values.empty() ? NAN : partfeed::bench::median(values);
}

double mean(const std::vector<double>& values) {
  if (values.empty()) return NAN;
  double sum = 0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

Analysed analyse(const Bench_part& p, int repetitions) {
  Analysed result;
  std::vector<double> times;
  for (int r = 0; r < std::max(repetitions, 1); ++r) {
    result.push.reset();
    result.part.reset();
    std::vector<Rational_point> outline = p.outline;
    const auto start = Clock::now();
    result.part.emplace(std::move(outline), p.center_of_mass, p.name);
    result.push.emplace(*result.part);
    times.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    sink = sink + result.push->size();
  }
  result.analysis_seconds = median(times);
  return result;
}

// A random point strictly inside the triangle (0, a, b): positive integer
// barycentric weights, exact.
Rational_point inside_triangle(Rng& rng, const Rational_point& a, const Rational_point& b) {
  const long w0 = 1 + static_cast<long>(below(rng, 1000)), wa = 1 + static_cast<long>(below(rng, 1000)),
             wb = 1 + static_cast<long>(below(rng, 1000));
  const Rational total(w0 + wa + wb);
  Rational_point p{(wa * a.x + wb * b.x) / total, (wa * a.y + wb * b.y) / total};
  p.x.canonicalize();
  p.y.canonicalize();
  return p;
}

// A random polygon star-shaped about the origin: 3..10 vertices, one jittered
// angle per sector (consecutive angles less than 180 degrees apart, so the
// origin is strictly inside), radii in [R/3, R] with R = 10^4, integer coordinates; or
// (every other candidate) the convex hull of such a polygon. The center of
// mass is random, strictly inside a random triangle of the fan from the origin,
// so strictly inside the polygon.
Bench_part random_candidate(Rng& rng, std::size_t serial) {
  constexpr double radius = 1e4;
  const bool convex = serial % 2 == 1;
  const std::size_t k = 3 + below(rng, 8);
  const double sector = 2 * pi / static_cast<double>(k);
  const double spread = k == 3 ? 0.4 : 0.8;  // the widest gap is (1 + spread) sectors
  Bench_part part;
  part.name = (convex ? "convex_" : "star_") + std::to_string(serial);
  for (std::size_t i = 0; i < k; ++i) {
    const double angle = sector * (static_cast<double>(i) + spread * unit(rng));
    const double r = radius * (1.0 / 3.0 + 2.0 / 3.0 * unit(rng));
    part.outline.push_back(integer_point(r * std::cos(angle), r * std::sin(angle)));
  }
  if (convex) part.outline = partfeed::Part(part.outline, Rational_point{0, 0}).hull();
  const std::size_t i = below(rng, part.outline.size());
  part.center_of_mass = inside_triangle(rng, part.outline[i], part.outline[(i + 1) % part.outline.size()]);
  return part;
}

// A near-regular polygon: vertex k at angle (k + j_k) 360 / n degrees with
// j_k uniform in [-jitter, jitter], on a circle of radius 10^9, rounded to
// integers; the center of mass is the circle's center. Every edge is a chord,
// whose foot from the center is its midpoint, so all n edges are stable; the
// jitter breaks the symmetry (by far more than the symmetry tolerance).
double growth_jitter = 0.25;

Bench_part near_regular(std::size_t n) {
  const double jitter = growth_jitter;
  constexpr double radius = 1e9;
  Rng rng(1000 + n);
  Bench_part part;
  part.name = "near_regular_" + std::to_string(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double j = jitter * (2 * unit(rng) - 1);  // unit() first: the same draws for every jitter
    const double angle = 2 * pi * (static_cast<double>(k) + j) / static_cast<double>(n);
    part.outline.push_back(integer_point(radius * std::cos(angle), radius * std::sin(angle)));
  }
  part.center_of_mass = Rational_point{0, 0};
  return part;
}

// ---------------------------------------------------------------- timing designs

enum class Outcome : int { designed, no_design, depth_limit, state_limit, timeout, failed, skipped };

struct Design_run {
  Outcome outcome = Outcome::skipped;
  double seconds = NAN;  // median wall-clock time (for a limit: time until the limit)
  int repetitions = 0;
  std::size_t fences = 0;
  double smallest_margin_degrees = 0;
  partfeed::Fence_search_statistics statistics;
  std::string message;
};

double total_wall_seconds = 0;
double total_cpu_seconds = 0;
double guard_seconds = 60;
bool use_guard = BENCH_FENCE_CAN_FORK;

// One design, timed; limits and errors are outcomes.
Design_run design_once(const partfeed::Push_function& push, const partfeed::Fence_options& options) {
  Design_run run;
  run.repetitions = 1;
  const std::clock_t cpu_start = std::clock();
  const auto start = Clock::now();
  try {
    const partfeed::Fence_design design = partfeed::design_fences(push, options);
    run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    run.outcome = design.status == partfeed::Fence_design::Status::designed ? Outcome::designed : Outcome::no_design;
    run.fences = design.fences.size();
    run.smallest_margin_degrees = design.smallest_margin_degrees;
    run.statistics = design.statistics;
    run.message = design.reason;
  } catch (const partfeed::Limit_exceeded& error) {
    run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    run.message = error.what();
    run.outcome = run.message.find("depth") != std::string::npos ? Outcome::depth_limit : Outcome::state_limit;
  } catch (const std::exception& error) {
    run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    run.outcome = Outcome::failed;
    run.message = error.what();
  }
  total_cpu_seconds += static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  total_wall_seconds += run.seconds;
  return run;
}

#if BENCH_FENCE_CAN_FORK
// What the child sends back: plain bytes, well under PIPE_BUF.
struct Wire_run {
  int outcome;
  double seconds;
  double cpu_seconds;
  std::size_t fences;
  double smallest_margin_degrees;
  std::size_t searches, states_expanded, layers, exact_decisions;
  char message[200];
};

// design_once in a child process, killed after guard_seconds.
Design_run guarded_design_once(const partfeed::Push_function& push, const partfeed::Fence_options& options) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error("fork failed");
  if (child == 0) {
    close(fds[0]);
    const double cpu_before = total_cpu_seconds;
    const Design_run run = design_once(push, options);
    Wire_run wire{};
    wire.outcome = static_cast<int>(run.outcome);
    wire.seconds = run.seconds;
    wire.cpu_seconds = total_cpu_seconds - cpu_before;
    wire.fences = run.fences;
    wire.smallest_margin_degrees = run.smallest_margin_degrees;
    wire.searches = run.statistics.searches;
    wire.states_expanded = run.statistics.states_expanded;
    wire.layers = run.statistics.layers;
    wire.exact_decisions = run.statistics.exact_decisions;
    std::snprintf(wire.message, sizeof(wire.message), "%s", run.message.c_str());
    const ssize_t written = write(fds[1], &wire, sizeof(wire));
    std::_Exit(written == static_cast<ssize_t>(sizeof(wire)) ? 0 : 1);
  }
  close(fds[1]);
  pollfd ready{fds[0], POLLIN, 0};
  const auto start = Clock::now();
  int polled;
  do {
    const double left = guard_seconds - std::chrono::duration<double>(Clock::now() - start).count();
    polled = left > 0 ? poll(&ready, 1, static_cast<int>(std::ceil(left * 1000))) : 0;
  } while (polled < 0 && errno == EINTR);
  Design_run run;
  run.repetitions = 1;
  if (polled == 0) {
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
    close(fds[0]);
    run.outcome = Outcome::timeout;
    run.seconds = guard_seconds;
    return run;
  }
  Wire_run wire{};
  std::size_t got = 0;
  while (got < sizeof(wire)) {
    const ssize_t n = read(fds[0], reinterpret_cast<char*>(&wire) + got, sizeof(wire) - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  close(fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  if (got != sizeof(wire)) {
    run.outcome = Outcome::failed;
    run.message = WIFSIGNALED(status) ? "the design process died of signal " + std::to_string(WTERMSIG(status))
                                      : "the design process exited without a result";
    return run;
  }
  run.outcome = static_cast<Outcome>(wire.outcome);
  run.seconds = wire.seconds;
  run.fences = wire.fences;
  run.smallest_margin_degrees = wire.smallest_margin_degrees;
  run.statistics.searches = wire.searches;
  run.statistics.states_expanded = wire.states_expanded;
  run.statistics.layers = wire.layers;
  run.statistics.exact_decisions = wire.exact_decisions;
  run.message = wire.message;
  total_wall_seconds += wire.seconds;
  total_cpu_seconds += wire.cpu_seconds;
  return run;
}
#endif

// The median of `repetitions` designs. The first runs under the guard; the
// others (in this process) only when it finished, as many as fit a budget of
// about 10 s.
Design_run timed_design(const partfeed::Push_function& push, const partfeed::Fence_options& options, int repetitions) {
#if BENCH_FENCE_CAN_FORK
  Design_run first = use_guard ? guarded_design_once(push, options) : design_once(push, options);
#else
  Design_run first = design_once(push, options);
#endif
  if (first.outcome == Outcome::timeout || first.outcome == Outcome::failed) return first;
  const int more = first.seconds > 10 ? 0 : std::min(repetitions, static_cast<int>(10.0 / first.seconds));
  if (more <= 0) return first;
  // The guarded run only probes (a fresh process: cold caches); the median is
  // of the in-process runs.
  std::vector<double> times;
  Design_run last;
  for (int r = 0; r < more; ++r) {
    last = design_once(push, options);
    times.push_back(last.seconds);
  }
  last.seconds = median(times);
  last.repetitions = static_cast<int>(times.size());
  return last;
}

// ---------------------------------------------------------------- machine

using partfeed::bench::available_cpus;
using partfeed::bench::compiler;
using partfeed::bench::cpu_model;
using partfeed::bench::load_average;
using partfeed::bench::utc_date;

// ---------------------------------------------------------------- output

using partfeed::bench::fixed;
using partfeed::bench::growth_exponent;
using partfeed::bench::milliseconds;

// The time column of a run: milliseconds, or what stopped it.
std::string time_cell(const Design_run& run) {
  switch (run.outcome) {
    case Outcome::designed:
      return milliseconds(run.seconds);
    case Outcome::no_design:
      return milliseconds(run.seconds) + " (no design)";
    case Outcome::depth_limit:
      return "depth limit (" + milliseconds(run.seconds) + ")";
    case Outcome::state_limit:
      return "state limit (" + milliseconds(run.seconds) + ")";
    case Outcome::timeout:
      return "> " + fixed(guard_seconds, 0) + " s (stopped)";
    case Outcome::failed:
      return "error: " + run.message;
    case Outcome::skipped:
      return "skipped";
  }
  return "?";
}

bool has_statistics(const Design_run& run) { return run.outcome == Outcome::designed || run.outcome == Outcome::no_design; }

std::string verdict(bool met) { return met ? "met" : "**missed**"; }

// ---------------------------------------------------------------- workloads

struct Example_result {
  std::size_t stable = 0;
  double analysis_seconds = 0;
  Design_run run;
};

struct Suite_result {
  std::size_t candidates = 0;
  std::vector<std::size_t> stable;
  std::vector<double> analysis_seconds;
  std::vector<Design_run> runs;
};

struct Growth_row {
  std::size_t requested = 0;
  std::size_t stable = 0;
  int symmetry_order = 1;
  double analysis_seconds = 0;
  Design_run standard;             // a fixed depth limit, max_fences = 64
  std::optional<Design_run> deep;  // max_fences = 1000, where the default hit its depth limit
};

Bench_part example_part(const std::string& path) {
  const partfeed::Part_description description = partfeed::read_part_description(path);
  const std::vector<Rational_point> expected = {integer_point(0, 0), integer_point(1950, 0), integer_point(1250, 3250),
                                                integer_point(575, 3250), integer_point(0, 2625)};
  if (description.vertices != expected || !description.center_of_mass ||
      *description.center_of_mass != integer_point(650, 1300))
    std::cerr << "bench_fence: warning: " << path << " is not seed 000's example part as the benchmark expects\n";
  return {description.name, description.vertices, description.center_of_mass};
}

Example_result run_example(const std::string& path, int repetitions) {
  const Bench_part part = example_part(path);
  const Analysed analysed = analyse(part, repetitions);
  Example_result result;
  result.stable = analysed.push->size();
  result.analysis_seconds = analysed.analysis_seconds;
  result.run = timed_design(*analysed.push, partfeed::Fence_options(), repetitions);
  std::cerr << "bench_fence: example part done\n";
  return result;
}

Suite_result run_suite(std::size_t count, int repetitions) {
  Suite_result result;
  Rng rng(31);
  while (result.runs.size() < count) {
    if (result.candidates > 100 * count) throw std::logic_error("too few random parts have 2 to 7 stable edges");
    const Bench_part candidate = random_candidate(rng, result.candidates++);
    std::size_t stable = 0;
    try {
      stable = partfeed::Push_function(partfeed::Part(candidate.outline, candidate.center_of_mass)).size();
    } catch (const partfeed::Invalid_part& error) {
      throw std::logic_error(candidate.name + ": the generator made an invalid part: " + error.what());
    }
    if (stable < 2 || stable > 7) continue;
    const Analysed analysed = analyse(candidate, repetitions);
    result.stable.push_back(stable);
    result.analysis_seconds.push_back(analysed.analysis_seconds);
    result.runs.push_back(timed_design(*analysed.push, partfeed::Fence_options(), repetitions));
  }
  std::cerr << "bench_fence: suite of " << count << " parts done\n";
  return result;
}

std::vector<Growth_row> run_growth(const std::vector<std::size_t>& sizes, int repetitions, bool deep_column) {
  std::vector<Growth_row> rows;
  bool standard_stopped = false, deep_stopped = false;
  // The library's default limit grows with the part; the table keeps the
  // two fixed limits it has always shown, so that its rows compare.
  partfeed::Fence_options standard_options;
  standard_options.max_fences = standard_max_fences;
  partfeed::Fence_options deep_options;
  deep_options.max_fences = 1000;
  for (std::size_t n : sizes) {
    Growth_row row;
    row.requested = n;
    const Analysed analysed = analyse(near_regular(n), std::min(repetitions, 5));
    row.stable = analysed.push->size();
    row.symmetry_order = analysed.push->symmetry_order();
    row.analysis_seconds = analysed.analysis_seconds;
    if (!standard_stopped) {
      row.standard = timed_design(*analysed.push, standard_options, repetitions);
      standard_stopped = row.standard.outcome == Outcome::timeout;
    }
    if (deep_column && row.standard.outcome == Outcome::depth_limit) {
      if (!deep_stopped) {
        row.deep = timed_design(*analysed.push, deep_options, repetitions);
        deep_stopped = row.deep->outcome == Outcome::timeout;
      } else {
        row.deep = Design_run();  // skipped
      }
    }
    std::cerr << "bench_fence: N = " << n << " done (" << time_cell(row.standard)
              << (row.deep ? ", max_fences 1000: " + time_cell(*row.deep) : "") << ")\n";
    rows.push_back(std::move(row));
  }
  return rows;
}

// ---------------------------------------------------------------- report

void print_report(const Example_result& example, const Suite_result& suite, const std::vector<Growth_row>& growth,
                  const std::string& command, const std::string& load_before, int example_repetitions,
                  int repetitions) {
  std::ostream& out = std::cout;
  out << "## Fence design\n\n";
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
  out << "- `design_fences(push)` with default options, the `Push_function` built beforehand. Median of "
      << example_repetitions << (example_repetitions == 1 ? " run" : " runs") << " for the example part and "
      << repetitions << " for every other part (fewer when they would take more than 10 s; one when a design takes more than 10 s); "
         "wall-clock times in milliseconds. Each design first runs once more, untimed for the median, in a child "
         "process that is stopped after "
      << fixed(guard_seconds, 0) << " s" << (use_guard ? "" : " (guard off in this run)") << ".\n";
  if (total_wall_seconds > 1.2 * total_cpu_seconds) {
    char text[160];
    std::snprintf(text, sizeof(text),
                  "- **Busy machine**: the timed runs took %.0f%% more wall-clock time than processor time; "
                  "the figures are inflated.\n",
                  100.0 * (total_wall_seconds / total_cpu_seconds - 1.0));
    out << text;
  }
  out << "\n";

  // 1 and 2.
  std::vector<double> suite_times, suite_fences, suite_stable;
  std::size_t suite_designed = 0, suite_other = 0;
  for (std::size_t i = 0; i < suite.runs.size(); ++i) {
    suite_stable.push_back(static_cast<double>(suite.stable[i]));
    if (suite.runs[i].outcome == Outcome::designed || suite.runs[i].outcome == Outcome::no_design)
      suite_times.push_back(suite.runs[i].seconds);
    if (suite.runs[i].outcome == Outcome::designed) {
      ++suite_designed;
      suite_fences.push_back(static_cast<double>(suite.runs[i].fences));
    } else if (suite.runs[i].outcome != Outcome::no_design) {
      ++suite_other;
    }
  }
  const double suite_max = suite_times.empty() ? NAN : *std::max_element(suite_times.begin(), suite_times.end());
  out << "| workload | stable edges | analysis | design | fences | searches | states expanded | exact decisions | seed (486DX4-100) |\n";
  out << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  const Design_run& e = example.run;
  out << "| seed 000 example part | " << example.stable << " | " << milliseconds(example.analysis_seconds) << " | "
      << time_cell(e) << " | " << (has_statistics(e) ? std::to_string(e.fences) : "–") << " | "
      << (has_statistics(e) ? std::to_string(e.statistics.searches) : "–") << " | "
      << (has_statistics(e) ? std::to_string(e.statistics.states_expanded) : "–") << " | "
      << (has_statistics(e) ? std::to_string(e.statistics.exact_decisions) : "–") << " | 750 |\n";
  std::size_t searches = 0, states = 0, exact = 0;
  for (const auto& r : suite.runs)
    if (has_statistics(r)) {
      searches += r.statistics.searches;
      states += r.statistics.states_expanded;
      exact += r.statistics.exact_decisions;
    }
  const double designs_with_stats = static_cast<double>(suite_times.size());
  out << "| random suite, mean of " << suite.runs.size() << " parts | " << fixed(mean(suite_stable), 2) << " | "
      << milliseconds(mean(suite.analysis_seconds)) << " | " << milliseconds(mean(suite_times)) << " | "
      << fixed(mean(suite_fences), 2) << " | " << fixed(static_cast<double>(searches) / designs_with_stats, 1) << " | "
      << fixed(static_cast<double>(states) / designs_with_stats, 1) << " | "
      << fixed(static_cast<double>(exact) / designs_with_stats, 1) << " | 1250 |\n";
  out << "| random suite, median | " << fixed(median(suite_stable), 0) << " | "
      << milliseconds(median(suite.analysis_seconds)) << " | " << milliseconds(median(suite_times)) << " | "
      << fixed(median(suite_fences), 0) << " | | | | |\n";
  out << "| random suite, slowest | | | " << milliseconds(suite_max) << " | | | | | |\n\n";

  out << "The suite: " << suite.runs.size() << " of " << suite.candidates
      << " seeded random candidates (alternately star-shaped and convex, 3 to 10 vertices, integer coordinates up "
         "to 10^4, a random exact center of mass inside the polygon) have 2 to 7 stable edges; "
      << suite_designed << " got a design";
  if (suite_designed + suite_other < suite.runs.size())
    out << ", " << suite.runs.size() - suite_designed - suite_other << " have none";
  if (suite_other > 0) out << ", " << suite_other << " stopped at a limit or failed";
  out << ". Stable edges per part:";
  for (std::size_t k = 2; k <= 7; ++k) {
    const auto c = std::count(suite.stable.begin(), suite.stable.end(), k);
    if (c > 0) out << " " << c << " × " << k << ";";
  }
  out << " fences per design: mean " << fixed(mean(suite_fences), 2) << ", range "
      << (suite_fences.empty() ? "–"
                               : fixed(*std::min_element(suite_fences.begin(), suite_fences.end()), 0) + "–" +
                                     fixed(*std::max_element(suite_fences.begin(), suite_fences.end()), 0))
      << ". *Analysis* is the `Part` and `Push_function` constructors.\n\n";

  // 3 and 4.
  out << "Near-regular polygons (vertex k at angle (k + j_k) · 360°/N, j_k uniform in ±" << fixed(growth_jitter, 2)
      << ", on a circle of radius 10^9, integer coordinates, center of mass at the center): every edge is stable. "
         "A row with max_fences 1000 follows each size whose design with max_fences 64 stopped at that depth limit; the "
         "statistics are `design.statistics` (a `Limit_exceeded` carries none).\n\n";
  out << "| N requested | stable edges | analysis | max_fences | design | fences | searches | states expanded | "
         "deepest layer | exact decisions | µs / state |\n";
  out << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::vector<double> x_standard, y_standard, x_all, y_all, x_fences, y_fences;
  auto print_run = [&](const Growth_row& row, const Design_run& run, std::size_t limit) {
    const bool stats = has_statistics(run);
    out << "| " << row.requested << " | " << row.stable;
    if (row.symmetry_order > 1) out << " (" << row.symmetry_order << "-fold)";
    out << " | " << milliseconds(row.analysis_seconds) << " | " << limit << " | " << time_cell(run) << " | "
        << (stats ? std::to_string(run.fences) : "–") << " | " << (stats ? std::to_string(run.statistics.searches) : "–")
        << " | " << (stats ? std::to_string(run.statistics.states_expanded) : "–") << " | "
        << (stats ? std::to_string(run.statistics.layers) : "–") << " | "
        << (stats ? std::to_string(run.statistics.exact_decisions) : "–") << " | "
        << (stats && run.statistics.states_expanded > 0
                ? fixed(1e6 * run.seconds / static_cast<double>(run.statistics.states_expanded), 1)
                : "–")
        << " |\n";
  };
  for (const auto& row : growth) {
    const Design_run& s = row.standard;
    print_run(row, s, standard_max_fences);
    if (row.deep) print_run(row, *row.deep, 1000);
    const double n = static_cast<double>(row.stable);
    if (s.outcome == Outcome::designed) {
      x_standard.push_back(n);
      y_standard.push_back(s.seconds);
    }
    const Design_run* best = s.outcome == Outcome::designed                    ? &s
                             : row.deep && row.deep->outcome == Outcome::designed ? &*row.deep
                                                                                  : nullptr;
    if (best) {
      x_all.push_back(n);
      y_all.push_back(best->seconds);
      x_fences.push_back(n);
      y_fences.push_back(static_cast<double>(best->fences));
    }
  }
  const bool deep_column = std::any_of(growth.begin(), growth.end(), [](const Growth_row& r) { return r.deep.has_value(); });
  out << "\nGrowth exponent (least-squares slope of log design time against log N, designed rows only): *"
      << fixed(growth_exponent(x_standard, y_standard), 2) << "* with max_fences 64 (" << x_standard.size() << " sizes)";
  if (deep_column)
    out << ", *" << fixed(growth_exponent(x_all, y_all), 2) << "* over every size designed with either limit ("
        << x_all.size() << " sizes)";
  out << "; the number of fences grows as N^" << fixed(growth_exponent(x_fences, y_fences), 2) << ".";
  bool stopped = false;
  for (const auto& row : growth)
    if (row.standard.outcome == Outcome::timeout || (row.deep && row.deep->outcome == Outcome::timeout)) stopped = true;
  if (stopped)
    out << " A design stopped after " << fixed(guard_seconds, 0)
        << " s; the larger sizes with the same max_fences were skipped.";
  out << "\n\n";

  // Targets.
  out << "Targets (reported, not asserted):\n\n";
  out << "- Example part under 1 ms: " << milliseconds(e.seconds) << " ms, "
      << verdict(e.outcome == Outcome::designed && e.seconds < 1e-3) << "\n";
  out << "- Random suite mean under 1 ms: " << milliseconds(mean(suite_times)) << " ms, "
      << verdict(suite_other == 0 && mean(suite_times) < 1e-3) << "\n";
  const auto hundred = std::find_if(growth.begin(), growth.end(), [](const Growth_row& r) { return r.requested == 100; });
  if (hundred != growth.end()) {
    const Design_run* best = hundred->standard.outcome == Outcome::designed ? &hundred->standard
                             : hundred->deep && hundred->deep->outcome == Outcome::designed ? &*hundred->deep
                                                                                            : nullptr;
    out << "- 100 stable edges under 1 s: "
        << (best ? milliseconds(best->seconds) + " ms" + (best == &hundred->standard ? "" : " (max_fences 1000)") + ", " +
                       verdict(best->seconds < 1.0)
                 : time_cell(hundred->standard) + (hundred->deep ? ", max_fences 1000: " + time_cell(*hundred->deep) : "") +
                       ", " + verdict(false))
        << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  bool only_example = false;
  bool only_suite = false;
  std::size_t only_stable = 0;
  std::size_t max_fences = 0;
  int only_repetitions = 0;
  std::string part_path = std::string(PARTFEED_DATA_DIR) + "/parts/seed000_example.json";
  std::string command = "bench_fence";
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
      } else if (arg == "--example") {
        only_example = true;
      } else if (arg == "--suite") {
        only_suite = true;
      } else if (arg == "--stable") {
        only_stable = std::stoul(value());
        if (only_stable < 3) throw std::invalid_argument("--stable is at least 3");
      } else if (arg == "--max-fences") {
        max_fences = std::stoul(value());
        if (max_fences < 1) throw std::invalid_argument("--max-fences is at least 1");
      } else if (arg == "--repetitions") {
        only_repetitions = std::stoi(value());
        if (only_repetitions < 1) throw std::invalid_argument("--repetitions is at least 1");
      } else if (arg == "--timeout") {
        guard_seconds = std::stod(value());
        if (!(guard_seconds > 0)) throw std::invalid_argument("--timeout is positive");
      } else if (arg == "--jitter") {
        growth_jitter = std::stod(value());
        if (!(growth_jitter >= 0 && growth_jitter < 0.5)) throw std::invalid_argument("--jitter lies in [0, 0.5)");
      } else if (arg == "--no-guard") {
        use_guard = false;
      } else if (arg == "--part") {
        part_path = value();
      } else if (arg == "--help" || arg == "-h") {
        std::cout << "Usage: bench_fence [--quick] [--example] [--suite] [--stable N] [--max-fences M] [--repetitions R]\n"
                     "                   [--timeout S] [--jitter J] [--no-guard] [--part FILE]\n"
                     "Times design_fences on seed 000's example part, a seeded suite of 31 random parts with 2 to 7\n"
                     "stable edges and near-regular polygons with 10 to 1000 stable edges; prints a Markdown section.\n"
                     "  --quick          example, 5 suite parts, N = 10 and 20, one repetition (a smoke run)\n"
                     "  --example        only seed 000's example part; prints one line\n"
                     "  --suite          only the random suite; prints one line\n"
                     "  --stable N       only the near-regular polygon with N stable edges; prints one line\n"
                     "  --max-fences M   with --stable: Fence_options::max_fences (default 64)\n"
                     "  --repetitions R  at most R runs per design (default 11; 21 for the example part)\n"
                     "  --timeout S      stop a design after S seconds (default 60) and skip larger sizes\n"
                     "  --jitter J       near-regular vertex angle jitter, in sectors (default 0.25)\n"
                     "  --no-guard       run designs in this process, without the timeout (for profilers)\n"
                     "  --part FILE      seed 000's example part (default " PARTFEED_DATA_DIR "/parts/seed000_example.json)\n";
        return 0;
      } else {
        throw std::invalid_argument("unknown option " + arg + " (try --help)");
      }
    } catch (const std::exception& error) {
      std::cerr << "bench_fence: " << arg << ": " << error.what() << "\n";
      return 2;
    }
  }

  const std::string load_before = load_average();
  try {
    if (only_suite) {
      const int repetitions = only_repetitions ? only_repetitions : 11;
      const Suite_result suite = run_suite(31, repetitions);
      std::vector<double> times;
      double searches = 0;
      for (const auto& r : suite.runs)
        if (has_statistics(r)) {
          times.push_back(r.seconds);
          searches += static_cast<double>(r.statistics.searches);
        }
      std::cout << "random suite: " << suite.runs.size() << " parts, " << times.size() << " designed or no design, design (ms) mean "
                << milliseconds(mean(times)) << ", median " << milliseconds(median(times)) << ", slowest "
                << (times.empty() ? "–" : milliseconds(*std::max_element(times.begin(), times.end()))) << " (medians of "
                << repetitions << "), " << fixed(searches / static_cast<double>(std::max<std::size_t>(times.size(), 1)), 1)
                << " searches per part\n";
      return 0;
    }
    if (only_stable != 0 || only_example) {
      const Analysed analysed = analyse(only_example ? example_part(part_path) : near_regular(only_stable), 1);
      partfeed::Fence_options options;
      if (max_fences != 0) options.max_fences = max_fences;
      const int repetitions = only_repetitions ? only_repetitions : 1;
      const Design_run run = timed_design(*analysed.push, options, repetitions);
      std::cout << analysed.part->name() << ": " << analysed.push->size() << " stable edges, analysis "
                << milliseconds(analysed.analysis_seconds) << " ms, design (ms) " << time_cell(run) << " (median of "
                << run.repetitions << "), " << run.fences << " fences, " << run.statistics.searches << " searches, "
                << run.statistics.states_expanded << " states expanded, deepest layer " << run.statistics.layers << ", "
                << run.statistics.exact_decisions << " exact decisions"
                << (run.outcome == Outcome::depth_limit || run.outcome == Outcome::state_limit ? " (" + run.message + ")" : "")
                << "\n";
      return 0;
    }
    const int repetitions = only_repetitions ? only_repetitions : quick ? 1 : 11;
    const int example_repetitions = only_repetitions ? only_repetitions : quick ? 1 : 21;
    const Example_result example = run_example(part_path, example_repetitions);
    const Suite_result suite = run_suite(quick ? 5 : 31, repetitions);
    const std::vector<std::size_t> sizes = quick ? std::vector<std::size_t>{10, 20}
                                                 : std::vector<std::size_t>{10, 20, 50, 100, 200, 500, 1000};
    const std::vector<Growth_row> growth = run_growth(sizes, repetitions, true);
    print_report(example, suite, growth, command, load_before, example_repetitions, repetitions);
  } catch (const std::exception& error) {
    std::cerr << "bench_fence: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
