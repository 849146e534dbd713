#pragma once
// What the designer harnesses share: a part read from the fuzzer's bytes
// under small limits (the reader harness covers large inputs at the default
// ones), how a broken invariant is reported, and the entry point's shape.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

#include "partfeed/errors.h"
#include "partfeed/part.h"
#include "partfeed/part_reader.h"

namespace partfeed::fuzz {

// Prints "HARNESS: WHAT" and aborts, which libFuzzer records as a crash.
[[noreturn]] inline void report_finding(const char* harness, const std::string& what) {
  std::fprintf(stderr, "%s: %s\n", harness, what.c_str());
  std::abort();
}

// The text as a part file (WKT when its first non-blank text is "POLYGON",
// JSON otherwise), within `max_vertices` and `max_coordinate_bits`. Throws
// partfeed::Error for what it refuses.
inline Part read_small_part(const std::string& text, std::size_t max_vertices, std::size_t max_coordinate_bits) {
  Part_limits limits;
  limits.max_vertices = max_vertices;
  limits.max_coordinate_bits = max_coordinate_bits;
  Part_description description = parse_part_text(text, "fuzz input", limits);
  return Part(std::move(description.vertices), std::move(description.center_of_mass), std::move(description.name),
              limits);
}

// One fuzzer input through `design`, the harness's check: inputs over
// `max_input_bytes` are skipped, and partfeed::Error (Parse_error,
// Invalid_part, Invalid_option, Limit_exceeded) is a documented outcome;
// anything else escapes to libFuzzer as a finding.
template <typename Design>
int run_designer_input(const std::uint8_t* data, std::size_t size, std::size_t max_input_bytes, Design design) {
  if (size > max_input_bytes) return 0;
  try {
    design(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const Error&) {
  }
  return 0;
}

}  // namespace partfeed::fuzz
