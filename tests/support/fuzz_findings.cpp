#include "support/fuzz_findings.h"

#include <algorithm>
#include <filesystem>

#include "partfeed/errors.h"
#include "partfeed/part_reader.h"

namespace partfeed::test {

std::vector<Saved_finding> saved_fuzz_findings(const std::string& directory) {
  std::vector<std::filesystem::path> paths;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  std::vector<Saved_finding> findings;
  for (const auto& path : paths) {
    try {
      findings.push_back({path.filename().string(), load_part(path.string())});
    } catch (const Error&) {
      // Refused by the reader, as it should be.
    }
  }
  return findings;
}

}  // namespace partfeed::test
