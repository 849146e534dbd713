// Guillotine trap designs on seeded random parts: every design passes the
// brute-force sweep at a finer resolution than the library's own check; where
// the designer finds no trap, a brute-force search over cut angles finds no
// clear one either; and the check rejects traps broken on purpose.

#include <catch2/catch.hpp>

#include <cmath>

#include "partfeed/guillotine_trap.h"
#include "trap/trap_test_parts.h"

using namespace partfeed;
using namespace partfeed::test;

namespace {

constexpr std::uint64_t seed = 4242;
constexpr double degree = 3.14159265358979323846 / 180;

struct Designed_part {
  Trap_test_part t;
  Push_function push;
  Safe_function safe;
};

Designed_part designed_part(std::size_t i) {
  Trap_test_part t = trap_test_part(seed, i);
  Push_function push(t.part);
  Safe_function safe(t.part);
  return {std::move(t), std::move(push), std::move(safe)};
}

// Largest lead of p over the others, at cut angles half a degree apart over
// the designer's default range, from the sweep's bounds alone (p's lower
// bound against the others' upper bounds).
double brute_force_best_lead(const Designed_part& d, int preferred) {
  const trap_check::Outline outline = sweep_outline(d.t.part);
  trap_check::Sweep_resolution coarse;
  coarse.directions = 360;
  double best = -INFINITY;
  for (double phi = default_min_trap_angle_degrees; phi <= 180 - default_min_trap_angle_degrees; phi += 0.5) {
    double others = 0, own = 0;
    for (const auto& s : d.push.stable_orientations()) {
      const double alpha = (270 - s.contact_normal.degrees() + 90 - phi) * degree;
      const auto b = trap_check::sweep_safe_width(outline, alpha, trap_check::Safety_rule::support_segment, coarse);
      if (s.index == preferred)
        own = b.lower;
      else
        others = std::max(others, b.upper);
    }
    best = std::max(best, own - others);
  }
  return best;
}

}  // namespace

TEST_CASE("trap designs on random parts pass a fine brute-force sweep", "[trap][property]") {
  trap_check::Sweep_resolution fine;
  fine.directions = 2880;
  fine.placements = 1000;
  int designed = 0, refused = 0;
  for (std::size_t i = 0; i < 150; ++i) {
    const Designed_part d = designed_part(i);
    for (const auto& s : d.push.stable_orientations()) {
      Trap_options options;
      options.orientation = s.index;
      const Trap_design design = design_guillotine_trap(d.t.part, d.push, d.safe, options);
      INFO(d.t.description << ", orientation " << s.index << ": " << design.message);
      if (design.status != Trap_status::designed) {
        ++refused;
        continue;
      }
      ++designed;
      REQUIRE(design.verified);
      const Guillotine_trap& trap = design.trap;
      CHECK(trap.width > trap.width_min);
      CHECK(trap.width <= trap.width_max);
      CHECK(trap.phi_min_degrees <= trap.phi_degrees);
      CHECK(trap.phi_degrees <= trap.phi_max_degrees);
      const trap_check::Outline outline = sweep_outline(d.t.part);
      // The whole reported range of phi feeds, not only its middle. (At its
      // very ends some orientation's safe width meets the width, closer than
      // the sweep's sampled placements resolve, so the check stays inside.)
      for (int k = 1; k < 8; ++k) {
        const double phi = trap.phi_min_degrees + (trap.phi_max_degrees - trap.phi_min_degrees) * k / 8;
        INFO("phi " << phi << " in the reported range [" << trap.phi_min_degrees << ", " << trap.phi_max_degrees << "]");
        CHECK(check_guillotine_trap(d.t.part, d.push, phi, trap.width).feeds(s.index));
      }
      for (const auto& o : design.orientations) {
        const bool passes = trap_check::sweep_passes_trap(outline, o.alpha_degrees * degree, trap.phi_degrees * degree,
                                                          trap.width, trap_check::Safety_rule::support_segment, fine);
        INFO("orientation " << o.index << " safe width " << o.safe_width << " at width " << trap.width);
        CHECK(passes == (o.index == s.index));
        CHECK(o.passes == (o.index == s.index));
      }
    }
  }
  // The suite must exercise both outcomes.
  CHECK(designed > 50);
  CHECK(refused > 5);
}

TEST_CASE("where the designer finds no trap, a brute-force search over cut angles finds no clear one",
          "[trap][property]") {
  int checked = 0;
  for (std::size_t i = 0; i < 60; ++i) {
    const Designed_part d = designed_part(i);
    for (const auto& s : d.push.stable_orientations()) {
      Trap_options options;
      options.orientation = s.index;
      const Trap_design design = design_guillotine_trap(d.t.part, d.push, d.safe, options);
      if (design.status == Trap_status::designed || design.reason == No_trap_reason::single_orientation) continue;
      ++checked;
      INFO(d.t.description << ", orientation " << s.index << ": " << design.message);
      // A clear lead: 0.2% of the part's size, well above the sweep's
      // bounds (typically 1e-5 of it wide).
      CHECK(brute_force_best_lead(d, s.index) < 0.002 * d.t.part.diameter());
    }
  }
  CHECK(checked > 0);
}

TEST_CASE("the trap check rejects traps broken on purpose", "[trap][checker]") {
  int broken_width = 0, broken_angle = 0;
  for (std::size_t i = 0; i < 60; ++i) {
    const Designed_part d = designed_part(i);
    const Trap_design design = design_guillotine_trap(d.t.part, d.push, d.safe);
    if (design.status != Trap_status::designed) continue;
    const Guillotine_trap& trap = design.trap;
    INFO(d.t.description << ", orientation " << design.preferred);
    REQUIRE(check_guillotine_trap(d.t.part, d.push, trap.phi_degrees, trap.width).feeds(design.preferred));

    // Wider than the preferred orientation's safe width: it falls too.
    const double too_wide = trap.width_max * 1.02 + 1e-3 * d.t.part.diameter();
    CHECK_FALSE(check_guillotine_trap(d.t.part, d.push, trap.phi_degrees, too_wide).feeds(design.preferred));
    ++broken_width;

    // Turned out of its range until F_safe says clearly that it no longer
    // feeds (some other orientation passes, or the preferred one falls).
    for (double step = 0.05; step < 30; step *= 2) {
      const double phi = trap.phi_max_degrees + step;
      if (phi >= 179.9) break;
      const double shift = 90 - phi;
      bool clearly_broken = false;
      for (const auto& o : design.orientations) {
        const double w = d.safe(o.alpha_degrees + shift);
        if (o.index == design.preferred ? w < trap.width * 0.98 : w > trap.width * 1.02) clearly_broken = true;
      }
      if (!clearly_broken) continue;
      INFO("phi " << phi << " beyond the range end " << trap.phi_max_degrees);
      CHECK_FALSE(check_guillotine_trap(d.t.part, d.push, phi, trap.width).feeds(design.preferred));
      ++broken_angle;
      break;
    }
  }
  CHECK(broken_width > 20);
  CHECK(broken_angle > 10);
}

TEST_CASE("gap mode agrees with the general design restricted to phi = 90 degrees", "[trap][property]") {
  int compared = 0;
  for (std::size_t i = 0; i < 90; ++i) {
    const Designed_part d = designed_part(i);
    for (const auto& s : d.push.stable_orientations()) {
      Trap_options gap_options;
      gap_options.orientation = s.index;
      gap_options.gap_only = true;
      const Trap_design gap = design_guillotine_trap(d.t.part, d.push, d.safe, gap_options);
      // The general design with phi held within 1e-4 degrees of 90.
      Trap_options narrow = gap_options;
      narrow.gap_only = false;
      narrow.min_trap_angle_degrees = 90 - 1e-4;
      const Trap_design general = design_guillotine_trap(d.t.part, d.push, d.safe, narrow);
      INFO(d.t.description << ", orientation " << s.index << ": gap: " << gap.message << "; general: "
                           << general.message);
      CHECK((gap.reason == general.reason || gap.status == general.status));
      // Where the lead at 90 degrees is clear of the narrow window's change
      // (4 r per radian over 1e-4 degrees), the two must agree.
      double own = 0, others = 0;
      for (const auto& o : d.push.stable_orientations()) {
        const double w = d.safe(270 - o.contact_normal.degrees());
        if (o.index == s.index)
          own = w;
        else
          others = std::max(others, w);
      }
      if (std::fabs(own - others) < 1e-4 * d.t.part.diameter()) continue;
      ++compared;
      CHECK(gap.status == general.status);
      if (gap.status == Trap_status::designed) {
        CHECK(gap.trap.phi_degrees == 90);
        CHECK(gap.trap.width_max == Approx(own));
        CHECK(gap.trap.width_min == Approx(others));
        CHECK(std::fabs(general.trap.phi_degrees - 90) < 2e-4);
        CHECK(general.trap.width == Approx(gap.trap.width).epsilon(1e-3));
      }
    }
  }
  CHECK(compared > 100);
}
