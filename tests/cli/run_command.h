#pragma once
// Runs one of the real command-line tools and captures what it printed.

#include <string>
#include <vector>

namespace partfeed::test {

struct Command_result {
  int status = -1;  // exit status
  std::string out;
  std::string err;
};

// Runs `program` with `arguments` (no shell parsing of the arguments).
Command_result run_command(const std::string& program, const std::vector<std::string>& arguments);

// The whole content of a file ("" when it cannot be read).
std::string read_file(const std::string& path);

}  // namespace partfeed::test
