// _partfeed: the C++ side of the Python package partfeed. It keeps the
// library's objects (part, push function, designs) and hands Python the
// library's own JSON and text reports, so that the Python results have
// exactly the CLIs' fields; the package (partfeed/*.py) turns them into
// read-only objects. Exact rationals cross as text ("p/q"), which the Python
// side turns into fractions.Fraction.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "exception_translation.h"
#include "part_state.h"
#include "partfeed/analysis_report.h"
#include "partfeed/errors.h"
#include "partfeed/fence_design.h"
#include "partfeed/fence_drawing.h"
#include "partfeed/fence_report.h"
#include "partfeed/guillotine_trap.h"
#include "partfeed/safe_function.h"
#include "partfeed/trap_drawing.h"
#include "partfeed/trap_report.h"
#include "partfeed/version.h"

namespace py = pybind11;

namespace partfeed::python {

namespace {

Text_point exact_text(const Rational_point& p) { return {p.x.get_str(), p.y.get_str()}; }

std::vector<Text_point> exact_text(const std::vector<Rational_point>& points) {
  std::vector<Text_point> text;
  text.reserve(points.size());
  for (const auto& p : points) text.push_back(exact_text(p));
  return text;
}

struct Fence_design_state {
  std::shared_ptr<Part_state> part;
  Fence_design design;
  std::optional<Fence_noise_result> noise;
  double noise_sigma_degrees = 0;
};

struct Trap_design_state {
  std::shared_ptr<Part_state> part;
  Trap_options options;  // the JSON and text reports word their header from them
  Trap_design design;    // made with part->safe, which the drawing reads
};

struct Noise_request {
  double sigma_degrees = 0;
  std::size_t trials = 0;
  std::uint64_t seed = 1;
};

std::shared_ptr<Fence_design_state> run_fence_design(const std::shared_ptr<Part_state>& part, Fence_options options,
                                                     std::optional<std::size_t> max_fences,
                                                     std::optional<Noise_request> noise) {
  if (noise && !(noise->sigma_degrees > 0)) throw Invalid_option("noise_sigma_degrees must be positive");
  if (noise && noise->trials < 1) throw Invalid_option("noise_trials must be at least 1");
  py::gil_scoped_release release;
  const std::lock_guard<std::mutex> lock(part->mutex);
  // None: the library's automatic limit (0), which grows with the part.
  options.max_fences = max_fences ? *max_fences : 0;
  auto state = std::make_shared<Fence_design_state>();
  state->part = part;
  state->design = design_fences(part->push, options);
  if (noise) {
    state->noise = simulate_fence_noise(part->push, state->design, options, noise->sigma_degrees, noise->trials, noise->seed);
    state->noise_sigma_degrees = noise->sigma_degrees;
  }
  return state;
}

std::shared_ptr<Trap_design_state> run_trap_design(const std::shared_ptr<Part_state>& part, const Trap_options& options) {
  py::gil_scoped_release release;
  const std::lock_guard<std::mutex> lock(part->mutex);
  // Checked before the safe function is built, as the CLI does.
  validate(options, part->push);
  if (!part->safe) part->safe.emplace(part->part);
  Trap_design design = design_guillotine_trap(part->part, part->push, *part->safe, options);
  return std::make_shared<Trap_design_state>(Trap_design_state{part, options, std::move(design)});
}

void bind_part(py::module_& m) {
  py::class_<Part_state, std::shared_ptr<Part_state>>(m, "Part", "A checked part and its push function (see partfeed.Part).")
      .def_static("from_file", &part_from_file, py::arg("path"), py::arg("symmetry_tolerance_degrees"))
      .def_static("from_text", &part_from_text, py::arg("text"), py::arg("source"), py::arg("symmetry_tolerance_degrees"))
      .def_static("from_outline", &part_from_outline, py::arg("vertices"), py::arg("center_of_mass"), py::arg("name"),
                  py::arg("symmetry_tolerance_degrees"))
      .def_property_readonly("name", [](const Part_state& s) { return s.part.name(); })
      .def_property_readonly("units", [](const Part_state& s) { return s.units; })
      .def_property_readonly("warnings", [](const Part_state& s) { return s.warnings; })
      .def_property_readonly("vertices", [](const Part_state& s) { return exact_text(s.part.vertices()); })
      .def_property_readonly("input_indices", [](const Part_state& s) { return s.part.input_indices(); })
      .def_property_readonly("center_of_mass", [](const Part_state& s) { return exact_text(s.part.center_of_mass()); })
      .def_property_readonly("center_of_mass_given", [](const Part_state& s) { return s.part.center_of_mass_given(); })
      .def_property_readonly("area", [](const Part_state& s) { return s.part.area().get_str(); })
      .def_property_readonly("area_centroid", [](const Part_state& s) { return exact_text(s.part.area_centroid()); })
      .def_property_readonly("hull", [](const Part_state& s) { return exact_text(s.part.hull()); })
      .def_property_readonly("input_was_clockwise", [](const Part_state& s) { return s.part.input_was_clockwise(); })
      .def_property_readonly("removed_vertex_count", [](const Part_state& s) { return s.part.removed_vertex_count(); })
      .def_property_readonly("diameter", [](const Part_state& s) { return s.part.diameter(); })
      .def_property_readonly("symmetry_tolerance_degrees",
                             [](const Part_state& s) { return s.push.symmetry_tolerance_degrees(); })
      .def("analysis_json",
           [](Part_state& s) {
             py::gil_scoped_release release;
             const std::lock_guard<std::mutex> lock(s.mutex);
             return analysis_json(s.part, s.push);
           })
      .def("analysis_text", [](Part_state& s) {
        py::gil_scoped_release release;
        const std::lock_guard<std::mutex> lock(s.mutex);
        return analysis_text(s.part, s.push);
      });
}

void bind_fence_design(py::module_& m) {
  py::class_<Fence_design_state, std::shared_ptr<Fence_design_state>>(m, "FenceDesign",
                                                                       "A fence design (see partfeed.FenceDesign).")
      .def_property_readonly("is_designed",
                             [](const Fence_design_state& s) { return s.design.status == Fence_design::Status::designed; })
      .def("json",
           [](Fence_design_state& s) {
             py::gil_scoped_release release;
             const std::lock_guard<std::mutex> lock(s.part->mutex);
             return fence_design_json(s.part->part, s.part->push, s.design, s.noise, s.noise_sigma_degrees);
           })
      .def("text",
           [](Fence_design_state& s) {
             py::gil_scoped_release release;
             const std::lock_guard<std::mutex> lock(s.part->mutex);
             return fence_design_text(s.part->part, s.part->push, s.design, s.noise, s.noise_sigma_degrees);
           })
      .def(
          "svg",
          [](Fence_design_state& s, double belt_width) {
            py::gil_scoped_release release;
            const std::lock_guard<std::mutex> lock(s.part->mutex);
            Fence_drawing_options drawing;
            drawing.belt_width = belt_width;
            return fence_design_svg(s.part->part, s.part->push, s.design, drawing);
          },
          py::arg("belt_width"));

  m.def(
      "design_fences",
      [](const std::shared_ptr<Part_state>& part, double min_fence_angle_degrees, double max_fence_angle_degrees,
         double fence_friction, std::optional<int> final_edge, bool unconstrained, double tail_lag_degrees,
         double min_tolerance_degrees, double optimisation_precision_degrees, std::optional<std::size_t> max_fences,
         std::size_t max_states, std::optional<double> noise_sigma_degrees, std::optional<std::size_t> noise_trials,
         std::uint64_t noise_seed) {
        Fence_options options;
        options.min_fence_angle_degrees = min_fence_angle_degrees;
        options.max_fence_angle_degrees = max_fence_angle_degrees;
        options.fence_friction = fence_friction;
        options.final_edge = final_edge;
        options.unconstrained = unconstrained;
        options.tail_lag_degrees = tail_lag_degrees;
        options.min_tolerance_degrees = min_tolerance_degrees;
        options.optimisation_precision_degrees = optimisation_precision_degrees;
        options.max_states = max_states;
        if (noise_sigma_degrees.has_value() != noise_trials.has_value())
          throw Invalid_option("noise_sigma_degrees and noise_trials go together: give both or neither");
        std::optional<Noise_request> noise;
        if (noise_sigma_degrees) noise = Noise_request{*noise_sigma_degrees, *noise_trials, noise_seed};
        return run_fence_design(part, options, max_fences, noise);
      },
      py::arg("part"), py::arg("min_fence_angle_degrees"), py::arg("max_fence_angle_degrees"), py::arg("fence_friction"),
      py::arg("final_edge"), py::arg("unconstrained"), py::arg("tail_lag_degrees"), py::arg("min_tolerance_degrees"),
      py::arg("optimisation_precision_degrees"), py::arg("max_fences"), py::arg("max_states"),
      py::arg("noise_sigma_degrees"), py::arg("noise_trials"), py::arg("noise_seed"));
}

void bind_trap_design(py::module_& m) {
  py::class_<Trap_design_state, std::shared_ptr<Trap_design_state>>(m, "TrapDesign",
                                                                    "A guillotine-trap design (see partfeed.TrapDesign).")
      .def_property_readonly("is_designed",
                             [](const Trap_design_state& s) { return s.design.status == Trap_status::designed; })
      .def("json",
           [](Trap_design_state& s) {
             py::gil_scoped_release release;
             const std::lock_guard<std::mutex> lock(s.part->mutex);
             return trap_design_json(s.part->part, s.part->push, s.design, s.options);
           })
      .def("text",
           [](Trap_design_state& s) {
             py::gil_scoped_release release;
             const std::lock_guard<std::mutex> lock(s.part->mutex);
             return trap_design_text(s.part->part, s.part->push, s.design, s.options);
           })
      .def("svg", [](Trap_design_state& s) {
        py::gil_scoped_release release;
        const std::lock_guard<std::mutex> lock(s.part->mutex);
        return trap_design_svg(s.part->part, *s.part->safe, s.design);
      });

  m.def(
      "design_guillotine_trap",
      [](const std::shared_ptr<Part_state>& part, int orientation, bool gap_only, double min_trap_angle_degrees) {
        Trap_options options;
        options.orientation = orientation;
        options.gap_only = gap_only;
        options.min_trap_angle_degrees = min_trap_angle_degrees;
        return run_trap_design(part, options);
      },
      py::arg("part"), py::arg("orientation"), py::arg("gap_only"), py::arg("min_trap_angle_degrees"));
}

}  // namespace

}  // namespace partfeed::python

PYBIND11_MODULE(_partfeed, m) {
  using namespace partfeed::python;
  m.doc() = "The C++ side of partfeed; use the package partfeed, which documents the API.";
  register_exception_translation();
  bind_part(m);
  bind_fence_design(m);
  bind_trap_design(m);
  m.attr("max_coordinate_bits") = partfeed::Part_limits().max_coordinate_bits;
  m.def("version", &partfeed::version, "The version of the partfeed library linked, \"MAJOR.MINOR.PATCH\".");
}
