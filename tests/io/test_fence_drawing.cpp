// The SVG writer, and fence designs laid out on a belt and drawn: seed 000's
// example part, on the default belt, a given belt and one too narrow.

#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "partfeed/errors.h"
#include "partfeed/fence_design.h"
#include "partfeed/fence_drawing.h"
#include "partfeed/part_reader.h"
#include "partfeed/push_function.h"
#include "partfeed/svg_writer.h"
#include "support/svg_inspection.h"

using namespace partfeed;
using partfeed::test::attribute_of;
using partfeed::test::count;
using partfeed::test::tag_problem;

namespace {

struct Designed_part {
  Part part;
  Push_function push;
  Fence_design design;
};

Designed_part designed(const std::string& file) {
  Part part = load_part(std::string(PARTFEED_DATA_DIR) + "/parts/" + file);
  Push_function push(part);
  Fence_design design = design_fences(push);
  return {std::move(part), std::move(push), std::move(design)};
}

const Designed_part& seed() {
  static const Designed_part seed = designed("seed000_example.json");
  return seed;
}

double angle_of(Belt_point from, Belt_point to) {
  return std::atan2(to.y - from.y, to.x - from.x) * 180.0 / 3.14159265358979323846;
}

double distance(Belt_point a, Belt_point b) { return std::hypot(a.x - b.x, a.y - b.y); }

double normalized(double degrees) {
  degrees = std::fmod(degrees, 360.0);
  return degrees < 0 ? degrees + 360.0 : degrees;
}

}  // namespace

TEST_CASE("the SVG writer flips y, prints numbers compactly and escapes text", "[io][svg]") {
  Svg_writer svg(0.01);
  CHECK(svg.number(1.5) == "1.5");
  CHECK(svg.number(2.0) == "2");
  CHECK(svg.number(-0.001) == "0");
  CHECK(svg.number(3.14159) == "3.14");
  CHECK(Svg_writer(5).number(1234.6) == "1235");
  svg.begin_group("shapes", "g1");
  svg.polyline({{0, 0}, {1, 2}, {1, 2.001}}, Svg_style{});
  Svg_path path;
  path.move_to({1, 0}).arc_to({0, 0}, 90, true);
  svg.path(path, Svg_style{});
  svg.end_group();
  svg.text({0, 0}, "a < b & c", Svg_text_style{});
  const std::string doc = svg.document(0);
  CHECK(doc.rfind("<svg", 0) == 0);
  CHECK(tag_problem(doc).empty());
  CHECK_THAT(doc, Catch::Matchers::Contains("points=\"0,0 1,-2\""));  // the repeated point is dropped
  CHECK_THAT(doc, Catch::Matchers::Contains("A1 1 0 0 0 0,-1"));      // counter-clockwise in the model
  CHECK_THAT(doc, Catch::Matchers::Contains("a &lt; b &amp; c"));
  CHECK(svg.upper_right().y >= 2);

  // Opacity is a fraction: the coordinate resolution (here whole units) must not round it.
  Svg_writer coarse(5);
  coarse.polygon({{0, 0}, {1000, 0}, {0, 1000}}, Svg_style{"faint", "black", 10, "red", 0.35});
  CHECK_THAT(coarse.document(0), Catch::Matchers::Contains("opacity=\"0.35\""));

  Svg_writer open;
  open.begin_group("never closed");
  CHECK_THROWS_AS(open.document(0), std::logic_error);
}

TEST_CASE("seed 000's design drawn: walls, one group per fence, the part at the entry and after each fence",
          "[io][svg][fence]") {
  const auto& s = seed();
  REQUIRE(s.design.status == Fence_design::Status::designed);
  const std::size_t fences = s.design.fences.size();
  const std::string svg = fence_design_svg(s.part, s.push, s.design, Fence_drawing_options());
  INFO(svg.substr(0, 400));
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK(tag_problem(svg).empty());
  CHECK(count(svg, "<svg") == 1);
  CHECK(count(svg, "</svg>") == 1);
  CHECK(count(svg, "class=\"wall\"") == 2);
  CHECK(count(svg, "class=\"fence\"") == fences);
  for (std::size_t i = 1; i <= fences; ++i) CHECK(count(svg, "id=\"fence-" + std::to_string(i) + "\"") == 1);
  CHECK(count(svg, "class=\"part\"") == fences + 1);
  CHECK(count(svg, "class=\"fence-line\"") == fences);
  CHECK_THAT(svg, Catch::Matchers::Contains("fence 1, f = "));
  CHECK_THAT(svg, Catch::Matchers::Contains("\u00b1"));
  CHECK_THAT(svg, Catch::Matchers::Contains("radius function r("));
  CHECK_THAT(svg, Catch::Matchers::Contains("push function F("));
  CHECK(count(svg, "class=\"stable\"") == 2 * s.push.size());  // marked on both plots
  CHECK(svg.size() < 100000);
}

TEST_CASE("a part too large or too small for a drawing's numbers is refused with its reach", "[io][svg][fence]") {
  // seed 000's example part scaled: its fence design is exact at any scale,
  // but a drawing's numbers are doubles read as single floats by viewers.
  const Part& example = seed().part;
  for (const char* factor : {"1e40", "1e160", "1e-40", "1e-400"}) {
    INFO("scaled by " << factor);
    const Rational k = parse_rational(factor);
    std::vector<Rational_point> outline;
    for (const auto& v : example.vertices()) outline.push_back({v.x * k, v.y * k});
    const Part part(outline, Rational_point{example.center_of_mass().x * k, example.center_of_mass().y * k});
    const Push_function push(part);
    const Fence_design design = design_fences(push);
    REQUIRE(design.status == Fence_design::Status::designed);
    CHECK(design.fences.size() == seed().design.fences.size());
    CHECK_THROWS_AS(fence_design_svg(part, push, design, Fence_drawing_options()), Limit_exceeded);
    CHECK_THROWS_WITH(fence_design_svg(part, push, design, Fence_drawing_options()),
                      Catch::Matchers::Contains("from its center of mass") && Catch::Matchers::Contains("scale its coordinates"));
  }
}

TEST_CASE("a given belt width is respected", "[io][svg][fence]") {
  const auto& s = seed();
  Fence_drawing_options options;
  options.belt_width = 20000;
  const Fence_layout layout = fence_layout(s.part, s.push, s.design, options);
  CHECK(layout.belt_width == 20000);
  CHECK(layout.belt_width_given);
  CHECK(layout.fits);
  const std::string svg = fence_design_svg(s.part, s.push, s.design, options);
  const auto x1 = attribute_of(svg, "class=\"wall\"", "x1");
  CHECK(std::set<std::string>(x1.begin(), x1.end()) == std::set<std::string>{"0", "20000"});
  CHECK(count(svg, "warning") == 0);
}

TEST_CASE("the default belt is about three part diameters, wider only when the design needs it", "[io][svg][fence]") {
  const auto& s = seed();
  const double diameter = s.part.diameter();
  const Fence_layout layout = fence_layout(s.part, s.push, s.design);
  CHECK_FALSE(layout.belt_width_given);
  CHECK(layout.fits);
  CHECK(layout.belt_width >= 3 * diameter);
  CHECK(layout.belt_width >= layout.narrowest_fitting_belt);
  CHECK(layout.belt_width <= std::max(3 * diameter, layout.narrowest_fitting_belt) * 1.02);

  const auto square = designed("square.json");
  const Fence_layout one_fence = fence_layout(square.part, square.push, square.design);
  CHECK(one_fence.belt_width == Approx(3 * square.part.diameter()).epsilon(0.02));
}

TEST_CASE("the layout follows the belt model: walls, angles, tangent tails, order, paths, resting edges",
          "[io][svg][fence]") {
  const auto& s = seed();
  const Fence_layout layout = fence_layout(s.part, s.push, s.design);
  const double w = layout.belt_width;
  REQUIRE(layout.fences.size() == s.design.fences.size());
  Belt_point incoming = layout.entry;  // centre of mass on its way to the next fence
  double previous_end = -1e300;
  for (std::size_t i = 0; i < layout.fences.size(); ++i) {
    const Fence& fence = s.design.fences[i];
    const Fence_placement& f = layout.fences[i];
    INFO("fence " << f.index);
    CHECK(f.index == fence.index);
    CHECK(f.wall == fence.wall);
    const bool left = f.wall == Wall::left;
    CHECK(f.mount.x == (left ? 0.0 : w));
    // The fence line makes angle f with the line across the belt.
    CHECK(normalized(angle_of(f.mount, f.tail_start)) ==
          Approx(normalized(left ? fence.fence_angle_degrees : 180.0 + fence.fence_angle_degrees)));
    // The tail: tangent to the fence at its free end, parallel to the belt at its own end.
    CHECK(distance(f.tail_center, f.tail_start) == Approx(f.tail_radius));
    CHECK(distance(f.tail_center, f.tail_end) == Approx(f.tail_radius));
    CHECK(f.tail_end.y == Approx(f.tail_center.y));
    CHECK(f.tail_end.x == Approx(f.tail_center.x + (left ? 1 : -1) * f.tail_radius));
    CHECK(f.tail_radius == Approx(s.part.diameter()).epsilon(0.01));
    // Inside the belt, clear of the far wall, in the order the part meets them.
    CHECK(f.tail_end.x > 0);
    CHECK(f.tail_end.x < w);
    CHECK(f.tail_end.y > previous_end);
    previous_end = f.tail_end.y;
    // The straight section crosses the path the part arrives on.
    CHECK(std::min(f.mount.x, f.tail_start.x) < incoming.x);
    CHECK(std::max(f.mount.x, f.tail_start.x) > incoming.x);
    const double t = (incoming.x - f.mount.x) / (f.tail_start.x - f.mount.x);
    CHECK(f.mount.y + t * (f.tail_start.y - f.mount.y) > incoming.y);  // downstream of the part
    CHECK(f.catches_part);
    CHECK(f.has_catch_margin);
    CHECK(f.leaves_room);
    // The part leaves resting on a predicted edge, the edge's normal facing the wall.
    const auto& resting = fence.resting_orientations;
    REQUIRE_FALSE(resting.empty());
    CHECK(f.resting_orientation == resting.front());
    const auto& o = s.push.stable_orientations()[static_cast<std::size_t>(f.resting_orientation - 1)];
    CHECK(normalized(o.contact_normal.degrees() + f.part_rotation_degrees) == Approx(left ? 180.0 : 0.0).margin(1e-9));
    CHECK(std::abs(f.part_position.x - f.tail_end.x) == Approx(o.radius));
    CHECK(f.part_position.y == Approx(f.tail_end.y));
    // And travels on with the belt, above where it came from.
    CHECK(f.part_position.y > incoming.y);
    incoming = f.part_position;
  }
  CHECK(layout.fences.back().resting_orientation == s.design.final_orientation);
  CHECK(layout.belt_begin_y < layout.entry.y);
  CHECK(layout.belt_end_y > layout.fences.back().part_position.y);
}

TEST_CASE("a belt too narrow for the design is still drawn, with a warning", "[io][svg][fence]") {
  const auto& s = seed();
  Fence_drawing_options options;
  options.belt_width = 1.2 * s.part.diameter();
  const Fence_layout layout = fence_layout(s.part, s.push, s.design, options);
  CHECK_FALSE(layout.fits);
  CHECK(layout.narrowest_fitting_belt > options.belt_width);
  const std::string svg = fence_design_svg(s.part, s.push, s.design, options);
  CHECK(tag_problem(svg).empty());
  CHECK_THAT(svg, Catch::Matchers::Contains("warning: the belt is too narrow"));
}

TEST_CASE("what cannot be drawn is refused", "[io][svg][fence]") {
  const auto& s = seed();
  Fence_drawing_options options;
  options.belt_width = s.part.diameter();
  CHECK_THROWS_AS(fence_design_svg(s.part, s.push, s.design, options), Invalid_option);
  options.belt_width = -1;
  CHECK_THROWS_AS(fence_design_svg(s.part, s.push, s.design, options), Invalid_option);
  options.belt_width = std::nan("");
  CHECK_THROWS_AS(fence_layout(s.part, s.push, s.design, options), Invalid_option);
  CHECK_THROWS_AS(fence_design_svg(s.part, s.push, Fence_design(), Fence_drawing_options()), Invalid_option);
  Fence_options plan;
  plan.unconstrained = true;
  const Fence_design push_plan = design_fences(s.push, plan);
  REQUIRE(push_plan.status == Fence_design::Status::designed);
  CHECK_THROWS_AS(fence_design_svg(s.part, s.push, push_plan, Fence_drawing_options()), Invalid_option);
}
