// The C interface (include/partfeed/partfeed.h): handles over the C++ types,
// options read from JSON, results written by the same report functions the
// command-line tools use, so that both give the same JSON.

#include "partfeed/partfeed.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "c_api/boundary.h"
#include "c_api/options_json.h"
#include "c_api/part_model.h"
#include "partfeed/analysis_report.h"
#include "partfeed/errors.h"
#include "partfeed/fence_design.h"
#include "partfeed/fence_drawing.h"
#include "partfeed/fence_report.h"
#include "partfeed/guillotine_trap.h"
#include "partfeed/part_reader.h"
#include "partfeed/trap_drawing.h"
#include "partfeed/trap_report.h"
#include "partfeed/version.h"

using partfeed::c_api::Part_model;

struct partfeed_part {
  std::shared_ptr<const Part_model> model;
  std::vector<std::string> warnings;
};

struct partfeed_fence_design {
  std::shared_ptr<const Part_model> model;
  partfeed::Fence_design design;
};

struct partfeed_trap_design {
  std::shared_ptr<const Part_model> model;
  partfeed::Trap_design design;
  partfeed::Trap_options options;  // trap_design_json words the header with them
};

namespace {

using namespace partfeed;
using namespace partfeed::c_api;

// Clears an out-parameter first, so that every failure leaves it NULL.
template <class T>
void clear_out(T** out, const char* parameter) {
  require(out, parameter);
  *out = nullptr;
}

partfeed_status make_part(Part part, std::vector<std::string> warnings, const Part_options& options,
                          partfeed_part** out) {
  auto handle = std::make_unique<partfeed_part>();
  handle->model = std::make_shared<const Part_model>(std::move(part), options.symmetry_tolerance_degrees);
  handle->warnings = std::move(warnings);
  *out = handle.release();
  return PARTFEED_OK;
}

// Option errors from inside the library name the option in words; say also
// which options argument it was.
[[noreturn]] void rethrow_as_option_error(const Invalid_option& e, const char* what) {
  throw Invalid_option(std::string(what) + ": " + e.what());
}

}  // namespace

extern "C" {

const char* partfeed_status_name(partfeed_status status) {
  switch (status) {
    case PARTFEED_OK: return "ok";
    case PARTFEED_NO_DESIGN: return "no_design";
    case PARTFEED_PARSE_ERROR: return "parse_error";
    case PARTFEED_INVALID_PART: return "invalid_part";
    case PARTFEED_INVALID_OPTION: return "invalid_option";
    case PARTFEED_LIMIT_EXCEEDED: return "limit_exceeded";
    case PARTFEED_INVALID_ARGUMENT: return "invalid_argument";
    case PARTFEED_OUT_OF_MEMORY: return "out_of_memory";
    case PARTFEED_INTERNAL_ERROR: return "internal_error";
  }
  return "unknown";
}

const char* partfeed_last_error_message(void) { return last_error(); }

const char* partfeed_version_string(void) { return partfeed::version(); }

void partfeed_string_free(char* text) { std::free(text); }

partfeed_status partfeed_part_from_file(const char* path, const char* options_json, partfeed_part** out) {
  return guarded([&] {
    clear_out(out, "out");
    require(path, "path");
    const Part_options options = read_part_options(options_json);
    std::vector<std::string> warnings;
    Part part = load_part(path, Part_limits(), &warnings);
    return make_part(std::move(part), std::move(warnings), options, out);
  });
}

partfeed_status partfeed_part_from_text(const char* text, const char* source_name, const char* options_json,
                                        partfeed_part** out) {
  return guarded([&] {
    clear_out(out, "out");
    require(text, "text");
    const std::string source = source_name ? source_name : "part";
    const Part_options options = read_part_options(options_json);
    Part_description description = parse_part_text(text, source, Part_limits());
    // The reader's warnings already start with the source name.
    std::vector<std::string> warnings = std::move(description.warnings);
    Part part = part_from_description(std::move(description), source);
    return make_part(std::move(part), std::move(warnings), options, out);
  });
}

void partfeed_part_free(partfeed_part* part) { delete part; }

partfeed_status partfeed_part_warnings_json(const partfeed_part* part, char** json_out) {
  return guarded([&] {
    clear_out(json_out, "json_out");
    require(part, "part");
    const nlohmann::json list = part->warnings;
    *json_out = copy_string(list.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    return PARTFEED_OK;
  });
}

partfeed_status partfeed_part_analysis_json(const partfeed_part* part, char** json_out) {
  return guarded([&] {
    clear_out(json_out, "json_out");
    require(part, "part");
    *json_out = copy_string(analysis_json(part->model->part(), part->model->push()));
    return PARTFEED_OK;
  });
}

partfeed_status partfeed_design_fences(const partfeed_part* part, const char* options_json,
                                       partfeed_fence_design** out) {
  return guarded([&] {
    clear_out(out, "out");
    require(part, "part");
    const Fence_options options = read_fence_options(options_json);
    auto handle = std::make_unique<partfeed_fence_design>();
    handle->model = part->model;
    try {
      // design_fences validates the options, and checks final_edge against the part.
      handle->design = design_fences(part->model->push(), options);
    } catch (const Invalid_option& e) {
      rethrow_as_option_error(e, "fence options");
    }
    const bool designed = handle->design.status == Fence_design::Status::designed;
    *out = handle.release();
    return designed ? PARTFEED_OK : PARTFEED_NO_DESIGN;
  });
}

void partfeed_fence_design_free(partfeed_fence_design* design) { delete design; }

partfeed_status partfeed_fence_design_json(const partfeed_fence_design* design, char** json_out) {
  return guarded([&] {
    clear_out(json_out, "json_out");
    require(design, "design");
    *json_out = copy_string(fence_design_json(design->model->part(), design->model->push(), design->design));
    return PARTFEED_OK;
  });
}

partfeed_status partfeed_fence_design_text(const partfeed_fence_design* design, char** text_out) {
  return guarded([&] {
    clear_out(text_out, "text_out");
    require(design, "design");
    *text_out = copy_string(fence_design_text(design->model->part(), design->model->push(), design->design));
    return PARTFEED_OK;
  });
}

partfeed_status partfeed_fence_design_svg(const partfeed_fence_design* design, const char* drawing_options_json,
                                          char** svg_out) {
  return guarded([&] {
    clear_out(svg_out, "svg_out");
    require(design, "design");
    const Fence_drawing_options options = read_fence_drawing_options(drawing_options_json);
    if (design->design.status != Fence_design::Status::designed)
      throw Invalid_argument("the fence design has status no_design: there are no fences to draw");
    // A push plan's fences hang from no wall; fence_layout would call that an
    // option error, but it is the design that cannot be drawn.
    for (const Fence& fence : design->design.fences)
      if (fence.wall == Wall::none)
        throw Invalid_argument("the fence design is a push plan (unconstrained): there is no belt to draw");
    try {
      *svg_out = copy_string(fence_design_svg(design->model->part(), design->model->push(), design->design, options));
    } catch (const Invalid_option& e) {
      rethrow_as_option_error(e, "fence drawing options");
    }
    return PARTFEED_OK;
  });
}

partfeed_status partfeed_design_guillotine_trap(const partfeed_part* part, const char* options_json,
                                                partfeed_trap_design** out) {
  return guarded([&] {
    clear_out(out, "out");
    require(part, "part");
    const Part_model& model = *part->model;
    auto handle = std::make_unique<partfeed_trap_design>();
    handle->model = part->model;
    handle->options = read_trap_options(options_json);
    try {
      // Before the safe function is built: a bad option should not cost it.
      validate(handle->options, model.push());
      handle->design = design_guillotine_trap(model.part(), model.push(), model.safe(), handle->options);
    } catch (const Invalid_option& e) {
      rethrow_as_option_error(e, "trap options");
    }
    const bool designed = handle->design.status == Trap_status::designed;
    *out = handle.release();
    return designed ? PARTFEED_OK : PARTFEED_NO_DESIGN;
  });
}

void partfeed_trap_design_free(partfeed_trap_design* design) { delete design; }

partfeed_status partfeed_trap_design_json(const partfeed_trap_design* design, char** json_out) {
  return guarded([&] {
    clear_out(json_out, "json_out");
    require(design, "design");
    *json_out =
        copy_string(trap_design_json(design->model->part(), design->model->push(), design->design, design->options));
    return PARTFEED_OK;
  });
}

partfeed_status partfeed_trap_design_text(const partfeed_trap_design* design, char** text_out) {
  return guarded([&] {
    clear_out(text_out, "text_out");
    require(design, "design");
    *text_out =
        copy_string(trap_design_text(design->model->part(), design->model->push(), design->design, design->options));
    return PARTFEED_OK;
  });
}

partfeed_status partfeed_trap_design_svg(const partfeed_trap_design* design, const char* drawing_options_json,
                                         char** svg_out) {
  return guarded([&] {
    clear_out(svg_out, "svg_out");
    require(design, "design");
    read_trap_drawing_options(drawing_options_json);
    if (design->design.status != Trap_status::designed)
      throw Invalid_argument("the trap design has status no_trap: there is no trap to draw");
    const Part_model& model = *design->model;
    *svg_out = copy_string(trap_design_svg(model.part(), model.safe(), design->design));
    return PARTFEED_OK;
  });
}

}  // extern "C"
