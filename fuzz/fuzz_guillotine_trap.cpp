// libFuzzer harness for the trap designer: the input is a part file (WKT
// when its first non-blank text is "POLYGON", JSON otherwise), read under
// small limits; then the push function, the safe function, and
// design_guillotine_trap with default options. partfeed::Error is fine; any
// other exception (the designer throws std::logic_error when the brute-force
// check rejects every candidate), a crash, a sanitizer report, a hang, a
// non-finite safe width, or a returned trap that the independent check does
// not confirm is a finding. See fuzz/README.md.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

#include "partfeed/errors.h"
#include "partfeed/guillotine_trap.h"
#include "partfeed/part.h"
#include "partfeed/part_reader.h"
#include "partfeed/push_function.h"
#include "small_part.h"
#include "partfeed/safe_function.h"

namespace {

constexpr std::size_t max_input_bytes = 4096;
constexpr std::size_t max_vertices = 48;
constexpr std::size_t max_coordinate_bits = 256;

[[noreturn]] void finding(const std::string& what) { partfeed::fuzz::report_finding("fuzz_guillotine_trap", what); }

void design(const std::string& text) {
  const partfeed::Part part = partfeed::fuzz::read_small_part(text, max_vertices, max_coordinate_bits);
  const partfeed::Push_function push(part);
  const partfeed::Safe_function safe(part);
  for (double w : safe.samples())
    if (!std::isfinite(w) || w < 0) finding("F_safe has a sample that is negative or not finite");

  const partfeed::Trap_design result = partfeed::design_guillotine_trap(part, push, safe);
  if (result.status != partfeed::Trap_status::designed) {
    if (result.message.empty()) finding("no trap, but no reason given");
    return;
  }
  if (!result.verified) finding("design_guillotine_trap returned an unverified design");
  const auto& trap = result.trap;
  if (!(trap.width > trap.width_min && trap.width <= trap.width_max)) finding("the width lies outside its range");
  if (!(trap.phi_min_degrees <= trap.phi_degrees && trap.phi_degrees <= trap.phi_max_degrees))
    finding("phi lies outside its range");
  // `verified` already says the check confirms phi itself; the range is a
  // claim of its own: the cut still feeds with phi turned halfway to either end.
  for (const double end : {trap.phi_min_degrees, trap.phi_max_degrees}) {
    const double turned = 0.5 * (trap.phi_degrees + end);
    if (!partfeed::check_guillotine_trap(part, push, turned, trap.width).feeds(result.preferred))
      finding("the trap does not feed at phi = " + std::to_string(turned) + ", inside its reported range");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return partfeed::fuzz::run_designer_input(data, size, max_input_bytes, design);
}
