#pragma once
// The saved fuzz findings (tests/data/fuzz_regressions/, one part file per
// finding), for the tests that replay them in every build: scripts/fuzz.sh
// replays them only in the fuzzing build.

#include <string>
#include <vector>

#include "partfeed/part.h"

namespace partfeed::test {

struct Saved_finding {
  std::string name;  // the file's name, e.g. fuzz_fence_design-9205eee3fdce12e2
  Part part;
};

// Every file in `directory` that loads as a part, in order of name. Files
// the reader refuses are left out: refusing them with a partfeed::Error is
// all that is asked of those.
std::vector<Saved_finding> saved_fuzz_findings(const std::string& directory);

}  // namespace partfeed::test
