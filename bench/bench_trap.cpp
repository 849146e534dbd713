// Times the guillotine-trap pipeline against part size: building the safe
// function (star hull and support cones), one evaluation of F_safe, its
// table of samples over half a turn, its pieces, the design (search and brute-force
// check), and the brute-force sweep's own cost per orientation. Prints a
// Markdown table of medians with a fitted growth exponent per column
// (docs/PERFORMANCE.md keeps the latest one).
//
// Usage: bench_trap [--quick] [--max-size N] [--max-design-size N] [--shape ellipse|star]
//   --quick              sizes 10^2 and 10^3, one repetition: a smoke run for ctest.
//   --max-size N         largest size timed (default 10^5).
//   --max-design-size N  largest size whose whole design is timed (default 10^5;
//                        above it only the safe function and the sweep).


#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <optional>
#include <iostream>
#include <string>
#include <vector>

#include "bench_outlines.h"
#include "bench_report.h"
#include "machine.h"
#include "median_timing.h"
#include "partfeed/guillotine_trap.h"
#include "partfeed/part_reader.h"
#include "partfeed/push_function.h"
#include "partfeed/safe_function.h"
#include "trap/part_frame.h"
#include "trap/safety_sweep.h"

#ifndef PARTFEED_BUILD_TYPE
#define PARTFEED_BUILD_TYPE "unknown"
#endif

namespace {

using namespace partfeed;

bench::Timing_totals totals;

double median_seconds(int repetitions, const std::function<void()>& prepare, const std::function<void()>& timed) {
  return bench::median_seconds(totals, repetitions, prepare, timed);
}

struct Row {
  std::string shape;
  std::size_t vertices = 0, stable = 0, cones = 0;
  double build = 0, evaluation = 0, table = 0, pieces = 0, design = 0, check = 0, sweep = 0;
  std::size_t piece_count = 0;
  std::string outcome;
};

enum Column {
  build_column,
  evaluation_column,
  table_column,
  pieces_column,
  design_column,
  total_column,
  check_column,
  sweep_column
};
double column(const Row& r, int c) {
  switch (c) {
    case build_column: return r.build;
    case evaluation_column: return r.evaluation;
    case table_column: return r.table;
    case pieces_column: return r.pieces;
    case design_column: return r.design;
    case total_column: return r.design > 0 ? r.build + r.table + r.design : 0;
    case check_column: return r.check;
    default: return r.sweep;
  }
}

double growth_exponent(const std::vector<Row>& rows, const std::string& shape, int c) {
  std::vector<double> sizes, seconds;
  for (const auto& r : rows) {
    if (r.shape != shape || !(column(r, c) > 0)) continue;
    sizes.push_back(static_cast<double>(r.vertices));
    seconds.push_back(column(r, c));
  }
  return bench::growth_exponent(sizes, seconds);
}

std::string ms(double seconds) { return bench::milliseconds(seconds); }

Row time_part(const bench::Outline& outline, int repetitions, bool with_design) {
  Part_description description = parse_part_json(outline.json, outline.shape + ".json");
  const Part part(std::move(description.vertices), description.center_of_mass, description.name);
  const Push_function push(part);
  Row row;
  row.shape = outline.shape;
  row.vertices = part.vertices().size();
  row.stable = push.size();
  std::optional<Safe_function> safe;
  row.build = median_seconds(repetitions, [] {}, [&] { safe.emplace(part); });
  row.cones = safe->support_cone_count();
  volatile double sink = 0;
  row.evaluation = median_seconds(repetitions, [] {}, [&] {
                     for (int k = 0; k < 100; ++k) sink = sink + (*safe)(1.8 * k + 0.3);
                   }) / 100;
  row.table = median_seconds(repetitions, [&] { safe.emplace(part); }, [&] { sink = sink + safe->samples()[0]; });
  row.pieces = median_seconds(repetitions, [&] { safe.emplace(part); }, [&] { row.piece_count = safe->pieces().size(); });
  const trap_check::Outline sweep_outline{trap_detail::about_center_of_mass(part, part.vertices())};
  const auto sweep_once = [&] {
    sink = sink + trap_check::sweep_safe_width(sweep_outline, 0.3, trap_check::Safety_rule::support_segment).lower;
  };
  // The first call on a thread builds the sweep's ray model and keeps it;
  // built here, untimed, every size times the same thing: one query.
  sweep_once();
  row.sweep = median_seconds(repetitions, [] {}, sweep_once);
  Trap_design design;
  if (!with_design) {
    row.outcome = "design not timed";
    return row;
  }
  row.design = median_seconds(repetitions, [] {}, [&] { design = design_guillotine_trap(part, push, *safe); });
  row.outcome = design.status == Trap_status::designed
                    ? "fed " + std::to_string(design.preferred) + (design.verified ? ", verified" : ", NOT verified")
                    : "no trap";
  if (design.status == Trap_status::designed) {
    row.check = median_seconds(repetitions, [] {}, [&] {
      check_guillotine_trap(part, push, design.trap.phi_degrees, design.trap.width);
    });
  }
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::size_t max_size = 100000;
  std::size_t max_design_size = 100000;
  std::string only_shape;
  std::string command = "bench_trap";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    command += " " + arg;
    if (arg == "--quick") {
      quick = true;
    } else if (arg == "--max-size" && i + 1 < argc) {
      max_size = std::stoul(argv[++i]);
      command += std::string(" ") + argv[i];
    } else if (arg == "--max-design-size" && i + 1 < argc) {
      max_design_size = std::stoul(argv[++i]);
      command += std::string(" ") + argv[i];
    } else if (arg == "--shape" && i + 1 < argc) {
      only_shape = argv[++i];
      command += " " + only_shape;
    } else {
      std::cerr << "usage: bench_trap [--quick] [--max-size N] [--max-design-size N] [--shape ellipse|star]\n";
      return arg == "--help" ? 0 : 2;
    }
  }
  const std::string load_before = bench::load_average();
  std::vector<std::size_t> sizes;
  for (std::size_t n = 100; n <= (quick ? 1000 : max_size); n *= 10) sizes.push_back(n);
  std::vector<Row> rows;
  for (const char* shape : {"ellipse", "star"}) {
    if (!only_shape.empty() && only_shape != shape) continue;
    for (std::size_t n : sizes) {
      const int repetitions = quick ? 1 : n <= 1000 ? 5 : 3;
      rows.push_back(time_part(std::string(shape) == "ellipse" ? bench::ellipse(n) : bench::star(n), repetitions,
                               n <= max_design_size));
      std::cerr << "bench_trap: " << shape << " " << n << " done\n";
    }
  }

  std::ostream& out = std::cout;
  out << "## Guillotine traps\n\n";
  out << "- Machine: " << bench::cpu_model() << ", " << bench::available_cpus() << " CPUs (one thread used); load average "
      << load_before << " before the run, " << bench::load_average() << " after\n";
  out << "- Compiler: " << bench::compiler() << "; build type " << PARTFEED_BUILD_TYPE << "\n";
  out << "- Date: " << bench::utc_date() << "\n";
  out << "- Command: `" << command << "`\n";
  out << (quick ? "- One run of each (--quick)" : "- Median of 5 runs up to 10^3 vertices, 3 above")
      << "; wall-clock milliseconds.\n";
  if (totals.machine_was_busy())
    out << "- **Busy machine**: the timed runs took " << static_cast<int>(totals.excess_percent())
        << "% more wall-clock time than processor time; the figures are inflated.\n";
  out << "\nColumns: *build* is `Safe_function`'s constructor (exact star hull, support cones, the cones listed "
         "per arc of orientations); *F_safe* one evaluation at one orientation; *table* its "
      << Safe_function::sample_count
      << " samples over half a turn (built once, on the first design); *pieces* the walk that lists its pieces "
         "(`Safe_function::pieces`, how many in brackets; not part of a design); *design* `design_guillotine_trap` with "
         "the table built (the search, then the brute-force check of every stable orientation); *whole* = build + "
         "table + design; *check* the brute-force check alone (`check_guillotine_trap`); *sweep* one brute-force "
         "`sweep_safe_width` query (support rule, default resolution) on its ray model, built beforehand. The growth exponent is the least-squares slope of "
         "log time against log vertices.\n\n";
  out << "| outline | vertices | stable | cones | build | F_safe | table | pieces | design | whole | check | sweep | result |\n";
  out << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const char* shape : {"ellipse", "star"}) {
    bool any = false;
    for (const auto& r : rows) {
      if (r.shape != shape) continue;
      any = true;
      out << "| " << r.shape << " | " << r.vertices << " | " << r.stable << " | " << r.cones << " | " << ms(r.build)
          << " | " << ms(r.evaluation) << " | " << ms(r.table) << " | " << ms(r.pieces) << " (" << r.piece_count
          << ") | " << (r.design > 0 ? ms(r.design) : "–") << " | "
          << (r.design > 0 ? ms(r.build + r.table + r.design) : "–") << " | " << (r.check > 0 ? ms(r.check) : "–")
          << " | " << ms(r.sweep)
          << " | " << r.outcome << " |\n";
    }
    if (!any) continue;
    out << "| " << shape << " | *growth exponent* | | |";
    for (int c = build_column; c <= sweep_column; ++c) {
      out << " *" << bench::fixed(growth_exponent(rows, shape, c), 2) << "* |";
    }
    out << " |\n";
  }
  return 0;
}
