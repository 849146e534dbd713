#pragma once
// What both command-line tools share: exit statuses and the guard that turns
// every failure into one line on stderr.

#include <functional>
#include <string>

namespace partfeed::cli {

enum Exit_status : int {
  design_found = 0,
  no_design = 1,
  bad_input = 2,  // bad input file, bad option, or a limit exceeded
};

// Runs `body` and returns its status; any exception becomes
// "PROGRAM: MESSAGE" on stderr and status 2 (3 for internal errors).
int run_guarded(const std::string& program, const std::function<int()>& body);

}  // namespace partfeed::cli
