#pragma once
// Runs independent jobs on both cores, keeping results in input order.

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace partfeed::cli {

// Calls job(i) for i in [0, count) on up to `workers` threads. The first
// exception a job throws is rethrown here after all threads finish.
inline void run_in_parallel(std::size_t count, const std::function<void(std::size_t)>& job, unsigned workers = 2) {
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(count);
  auto worker = [&] {
    for (std::size_t i; (i = next++) < count;) {
      try {
        job(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> threads;
  const unsigned extra = static_cast<unsigned>(std::min<std::size_t>(workers, count)) - (count > 0 ? 1 : 0);
  for (unsigned t = 0; t < extra; ++t) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace partfeed::cli
