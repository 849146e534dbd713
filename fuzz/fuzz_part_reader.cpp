// libFuzzer harness for the part readers: the input is read both as JSON and
// as WKT, and each description that parses is built into a Part. The only
// acceptable failure is a partfeed::Error (Parse_error, Invalid_part,
// Limit_exceeded); any other exception, a crash, a sanitizer report, a broken
// invariant below, or a hang (-timeout) is a finding. See fuzz/README.md.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

#include "partfeed/errors.h"
#include "partfeed/part.h"
#include "partfeed/part_reader.h"

namespace {

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "fuzz_part_reader: %s\n", what);
  std::abort();
}

// Invariants Part documents for every part it accepts.
void check_part(const partfeed::Part& part) {
  if (part.vertices().size() < 3) finding("Part accepted fewer than three vertices");
  if (part.input_indices().size() != part.vertices().size()) finding("input_indices() and vertices() differ in size");
  if (part.hull().size() < 3) finding("Part's hull has fewer than three vertices");
  if (part.hull().size() > part.vertices().size()) finding("Part's hull has more vertices than the outline");
  if (sgn(part.area()) <= 0) finding("Part accepted a non-positive area");
  (void)part.diameter();
}

void build_part(partfeed::Part_description description) {
  try {
    const partfeed::Part part(std::move(description.vertices), std::move(description.center_of_mass),
                              std::move(description.name));
    check_part(part);
  } catch (const partfeed::Error&) {
    // Invalid_part or Limit_exceeded: a refused part, as documented.
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    build_part(partfeed::parse_part_json(text, "fuzz.json"));
  } catch (const partfeed::Error&) {
  }
  try {
    build_part(partfeed::parse_part_wkt(text, "fuzz.wkt"));
  } catch (const partfeed::Error&) {
  }
  return 0;
}
