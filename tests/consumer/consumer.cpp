// A program outside the project, built against an installed partfeed: it
// proves that the installed headers and libraries are enough (no CGAL, no
// sources) and that the API works across the shared libraries' boundary,
// exceptions included.
//
//   consumer DATA_DIR

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <partfeed/errors.h>
#include <partfeed/fence_design.h>
#include <partfeed/fence_drawing.h>
#include <partfeed/fence_report.h>
#include <partfeed/guillotine_trap.h>
#include <partfeed/part.h>
#include <partfeed/part_reader.h>
#include <partfeed/push_function.h>
#include <partfeed/safe_function.h>
#include <partfeed/trap_report.h>
#include <partfeed/version.h>

namespace {

int failures = 0;

void expect(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "FAILED: %s\n", what);
    ++failures;
  }
}

bool contains(const std::string& text, const char* piece) { return text.find(piece) != std::string::npos; }

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer DATA_DIR\n");
    return 2;
  }
  const std::string parts = std::string(argv[1]) + "/parts/";

  expect(std::strcmp(partfeed::version(), PARTFEED_VERSION_STRING) == 0, "version() matches the headers");

  // The seed part of both papers: fences and a trap, verified.
  const partfeed::Part part = partfeed::load_part(parts + "seed000_example.json");
  const partfeed::Push_function push(part);
  expect(push.size() == 4, "the seed part has 4 stable orientations");

  const partfeed::Fence_design fences = partfeed::design_fences(push);
  expect(fences.status == partfeed::Fence_design::Status::designed, "fences designed");
  expect(!fences.fences.empty() && fences.verification.passed, "fences verified");
  expect(fences.smallest_margin_degrees > 0, "fences have tolerances");
  expect(contains(partfeed::fence_design_json(part, push, fences), "\"verified\":true"), "fence JSON says verified");
  expect(contains(partfeed::fence_design_svg(part, push, fences), "<svg"), "fence drawing");

  const partfeed::Safe_function safe(part);
  const partfeed::Trap_design trap = partfeed::design_guillotine_trap(part, push, safe);
  expect(trap.status == partfeed::Trap_status::designed && trap.verified, "trap designed and verified");
  expect(trap.trap.phi_min_degrees < trap.trap.phi_degrees && trap.trap.phi_degrees < trap.trap.phi_max_degrees,
         "phi inside its range");
  expect(trap.trap.width_min < trap.trap.width && trap.trap.width <= trap.trap.width_max, "width inside its range");
  int passing = 0;
  for (const partfeed::Trap_orientation& orientation : trap.orientations) passing += orientation.passes ? 1 : 0;
  expect(passing == 1, "exactly one orientation passes the trap");
  expect(partfeed::check_guillotine_trap(part, push, trap.trap.phi_degrees, trap.trap.width).feeds(trap.preferred),
         "the independent check confirms the trap");
  expect(contains(partfeed::trap_design_json(part, push, trap), "\"status\":\"designed\""), "trap JSON");

  // No design is a result, not an error.
  const partfeed::Part rectangle = partfeed::load_part(parts + "rectangle_2x1.json");
  const partfeed::Push_function rectangle_push(rectangle);
  const partfeed::Trap_design no_trap =
      partfeed::design_guillotine_trap(rectangle, rectangle_push, partfeed::Safe_function(rectangle));
  expect(no_trap.status == partfeed::Trap_status::no_trap &&
             no_trap.reason == partfeed::No_trap_reason::parallel_stable_edges,
         "a rectangle has no trap: parallel stable edges");

  // Errors are caught by type across the libraries' boundary.
  bool caught_invalid_part = false;
  try {
    const std::vector<partfeed::Rational_point> bow_tie{{0, 0}, {2, 2}, {2, 0}, {0, 2}};
    partfeed::Part crossing(bow_tie);
  } catch (const partfeed::Invalid_part& error) {
    caught_invalid_part = contains(error.what(), "vert") || contains(error.what(), "edge");
  }
  expect(caught_invalid_part, "a crossing outline throws Invalid_part naming its vertices or edges");

  bool caught_parse_error = false;
  try {
    partfeed::load_part(parts + "no_such_part.json");
  } catch (const partfeed::Parse_error& error) {
    caught_parse_error = contains(error.what(), "no_such_part.json");
  }
  expect(caught_parse_error, "a missing file throws Parse_error naming it");

  bool caught_invalid_option = false;
  try {
    partfeed::Trap_options options;
    options.min_trap_angle_degrees = 95;
    partfeed::validate(options, push);
  } catch (const partfeed::Invalid_option&) {
    caught_invalid_option = true;
  }
  expect(caught_invalid_option, "an out-of-range option throws Invalid_option");

  if (failures == 0) std::printf("consumer: all checks passed (partfeed %s)\n", partfeed::version());
  return failures == 0 ? 0 : 1;
}
