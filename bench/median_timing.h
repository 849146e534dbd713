#pragma once
// Median wall-clock timing for the benchmarks, with the totals that tell a
// busy machine: wall time well above processor time means other programs
// competed for the CPU, and the report says so.

#include <algorithm>
#include <chrono>
#include <ctime>
#include <functional>
#include <vector>

namespace partfeed::bench {

struct Timing_totals {
  double wall_seconds = 0;
  double cpu_seconds = 0;
  bool machine_was_busy() const { return wall_seconds > 1.2 * cpu_seconds; }
  double excess_percent() const { return 100.0 * (wall_seconds / cpu_seconds - 1.0); }
};

inline double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t m = values.size() / 2;
  return values.size() % 2 == 1 ? values[m] : 0.5 * (values[m - 1] + values[m]);
}

// Median wall time of `timed`, run `repetitions` times; `prepare` runs before
// each repetition, off the clock. Adds the timed runs to `totals`.
inline double median_seconds(Timing_totals& totals, int repetitions, const std::function<void()>& prepare,
                             const std::function<void()>& timed) {
  std::vector<double> times;
  for (int r = 0; r < repetitions; ++r) {
    prepare();
    const std::clock_t cpu_start = std::clock();
    const auto start = std::chrono::steady_clock::now();
    timed();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    totals.cpu_seconds += static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    totals.wall_seconds += wall;
    times.push_back(wall);
  }
  return median(times);
}

}  // namespace partfeed::bench
