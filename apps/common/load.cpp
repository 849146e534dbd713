#include "common/load.h"

#include <iostream>
#include <vector>

#include "partfeed/part_reader.h"

namespace partfeed::cli {

Part load_part_reporting_warnings(const std::string& path) {
  std::vector<std::string> warnings;
  Part part = load_part(path, Part_limits(), &warnings);
  for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
  return part;
}

}  // namespace partfeed::cli
