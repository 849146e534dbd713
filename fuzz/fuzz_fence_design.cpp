// libFuzzer harness for the fence designer: the input is a part file (WKT
// when its first non-blank text is "POLYGON", JSON otherwise, as
// read_part_description decides), read under small limits; then the push
// function, design_fences with default options except a small search limit,
// and verify_fence_design on every design returned. partfeed::Error
// (including Limit_exceeded) is fine; any other exception, a crash, a
// sanitizer report, a hang (-timeout), or a returned design that its own
// verifier rejects is a finding. See fuzz/README.md.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

#include "partfeed/errors.h"
#include "partfeed/fence_design.h"
#include "partfeed/part.h"
#include "partfeed/part_reader.h"
#include "partfeed/push_function.h"
#include "small_part.h"

namespace {

// Keep each run short: the designer's cost grows with the number of stable
// orientations and the size of the coordinates, which the reader harness
// already covers at full size.
constexpr std::size_t max_input_bytes = 4096;
constexpr std::size_t max_vertices = 64;
constexpr std::size_t max_coordinate_bits = 256;
constexpr std::size_t max_states = 20'000;

[[noreturn]] void finding(const std::string& what) { partfeed::fuzz::report_finding("fuzz_fence_design", what); }

void design(const std::string& text) {
  const partfeed::Part part = partfeed::fuzz::read_small_part(text, max_vertices, max_coordinate_bits);
  const partfeed::Push_function push(part);

  partfeed::Fence_options options;
  options.max_states = max_states;
  const partfeed::Fence_design result = partfeed::design_fences(push, options);
  if (result.status != partfeed::Fence_design::Status::designed) return;

  if (!result.verification.passed) finding("design_fences returned a design whose verification failed: " + result.verification.message);
  // max_fences 0: the library's automatic limit, max(64, 2N + 2).
  if (result.fences.size() > std::max<std::size_t>(64, 2 * push.size() + 2))
    finding("design_fences returned more fences than its depth limit");
  const partfeed::Fence_verification check = partfeed::verify_fence_design(push, result.fences, options);
  if (!check.passed) finding("verify_fence_design rejects a design that design_fences returned: " + check.message);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return partfeed::fuzz::run_designer_input(data, size, max_input_bytes, design);
}
