// Designs both devices for a part file with partfeed's C++ API and prints
// what a CAD plugin would show: the fences, then the trap.
//
//   design_part PART_FILE
//
// Build it against an installed partfeed (docs/API.md):
//   find_package(partfeed CONFIG REQUIRED)
//   target_link_libraries(design_part PRIVATE partfeed::partfeed)

#include <cstdio>
#include <exception>

#include <partfeed/errors.h>
#include <partfeed/fence_design.h>
#include <partfeed/guillotine_trap.h>
#include <partfeed/part_reader.h>
#include <partfeed/push_function.h>
#include <partfeed/safe_function.h>
#include <partfeed/version.h>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: design_part PART_FILE\n");
    return 2;
  }
  try {
    const partfeed::Part part = partfeed::load_part(argv[1]);
    const partfeed::Push_function push(part);
    std::printf("partfeed %s: %s, %zu stable orientations\n", partfeed::version(), part.name().c_str(), push.size());

    // Fences on a conveyor belt: belt frame, degrees.
    const partfeed::Fence_design fences = partfeed::design_fences(push);
    if (fences.status == partfeed::Fence_design::Status::designed) {
      for (const partfeed::Fence& fence : fences.fences)
        std::printf("fence %d on the %s wall at %.3f deg (+- %.3f)\n", fence.index, partfeed::wall_name(fence.wall),
                    fence.fence_angle_degrees, fence.tolerance_degrees);
      std::printf("parts leave on stable orientation %d; verified: %s\n", fences.final_orientation,
                  fences.verification.passed ? "yes" : "no");
    } else {
      std::printf("no fence design: %s\n", fences.reason.c_str());
    }

    // A guillotine trap on a vibratory-bowl track: track frame, part units.
    const partfeed::Safe_function safe(part);
    const partfeed::Trap_design trap = partfeed::design_guillotine_trap(part, push, safe);
    if (trap.status == partfeed::Trap_status::designed) {
      std::printf("trap feeds orientation %d: phi %.3f deg in [%.3f, %.3f], width %.3f in (%.3f, %.3f]; verified: %s\n",
                  trap.preferred, trap.trap.phi_degrees, trap.trap.phi_min_degrees, trap.trap.phi_max_degrees,
                  trap.trap.width, trap.trap.width_min, trap.trap.width_max, trap.verified ? "yes" : "no");
    } else {
      std::printf("no trap: %s\n", trap.message.c_str());
    }
    return 0;
  } catch (const partfeed::Error& error) {  // bad file, bad part, option or limit
    std::fprintf(stderr, "design_part: %s\n", error.what());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "design_part: internal error: %s\n", error.what());
    return 3;
  }
}
