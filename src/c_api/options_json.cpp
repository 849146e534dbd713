#include "c_api/options_json.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <optional>
#include <set>
#include <string>

#include "partfeed/errors.h"

namespace partfeed::c_api {
namespace {

using Json = nlohmann::json;

// Options are flat; deeper values can only be mistakes, and a bound keeps a
// hostile string from building a deep tree.
constexpr int max_depth = 16;

// Messages go to hosts that may show them in a UI or decode them as UTF-8:
// keep the bytes of a JSON error excerpt printable ASCII.
std::string printable(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  return text;
}

// A rejected value as JSON, cut short like the part reader's quotes.
std::string shown(const Json& value) {
  std::string text = value.dump(-1, ' ', true, Json::error_handler_t::replace);
  if (text.size() > 40) text = text.substr(0, 40) + "...";
  return text;
}

std::string quoted_key(const std::string& key) { return Json(key).dump(-1, ' ', true, Json::error_handler_t::replace); }

bool is_blank(const char* text) {
  for (; *text != '\0'; ++text)
    if (!std::strchr(" \t\r\n", *text)) return false;
  return true;
}

// One options object: parsed, checked against its known keys, then read key
// by key. Each read leaves the value alone when the key is absent.
class Options_object {
 public:
  Options_object(const char* text, std::string what, std::initializer_list<const char*> keys) : what_(std::move(what)) {
    if (text == nullptr || is_blank(text)) {
      object_ = Json::object();
      return;
    }
    std::set<std::string> seen;
    const Json::parser_callback_t refuse_duplicates = [&](int depth, Json::parse_event_t event, Json& parsed) {
      if (event == Json::parse_event_t::key && depth == 1 && !seen.insert(parsed.get<std::string>()).second)
        fail("duplicate key " + quoted_key(parsed.get<std::string>()));
      if ((event == Json::parse_event_t::object_start || event == Json::parse_event_t::array_start) && depth >= max_depth)
        fail("nested deeper than " + std::to_string(max_depth) + " levels");
      return true;
    };
    try {
      object_ = Json::parse(text, refuse_duplicates);
    } catch (const Json::exception& e) {
      // nlohmann's what() starts with "[json.exception.parse_error.101] ".
      std::string message = e.what();
      const std::size_t end_of_tag = message.find("] ");
      if (end_of_tag != std::string::npos) message.erase(0, end_of_tag + 2);
      fail("invalid JSON: " + printable(message));
    }
    if (!object_.is_object()) fail("expected a JSON object, got " + std::string(object_.type_name()));
    for (const auto& item : object_.items()) {
      bool known = false;
      for (const char* key : keys) known = known || item.key() == key;
      if (!known) {
        std::string list;
        for (const char* key : keys) list += (list.empty() ? "" : ", ") + std::string(key);
        fail("unknown key " + quoted_key(item.key()) +
             (list.empty() ? "; there are no keys yet" : "; the keys are " + list));
      }
    }
  }


  void read(const char* key, double& value) const {
    if (const Json* v = find(key)) {
      if (!v->is_number()) wrong_type(key, "a number", *v);
      value = v->get<double>();
    }
  }

  void read(const char* key, bool& value) const {
    if (const Json* v = find(key)) {
      if (!v->is_boolean()) wrong_type(key, "true or false", *v);
      value = v->get<bool>();
    }
  }

  void read(const char* key, int& value) const {
    if (const Json* v = find(key)) {
      const bool fits = v->is_number_unsigned()  ? v->get<std::uint64_t>() <= std::numeric_limits<int>::max()
                        : v->is_number_integer() ? v->get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                                                       v->get<std::int64_t>() <= std::numeric_limits<int>::max()
                                                 : false;
      if (!fits) wrong_type(key, "an integer", *v);
      value = v->get<int>();
    }
  }

  void read(const char* key, std::size_t& value) const {
    if (const Json* v = find(key)) {
      // nlohmann stores every non-negative integer as unsigned.
      if (!v->is_number_unsigned() || v->get<std::uint64_t>() > std::numeric_limits<std::size_t>::max())
        wrong_type(key, "a non-negative integer", *v);
      value = v->get<std::size_t>();
    }
  }

  // null is the C++ std::nullopt here, the one place where null means
  // something (Python's None, C#'s null).
  void read(const char* key, std::optional<int>& value) const {
    if (object_.contains(key) && object_.at(key).is_null()) {
      value.reset();
      return;
    }
    int given = value.value_or(0);
    if (find(key)) {
      read(key, given);
      value = given;
    }
  }

  [[noreturn]] void fail(const std::string& message) const { throw Invalid_option(what_ + ": " + message); }

 private:
  const Json* find(const char* key) const {
    const auto it = object_.find(key);
    if (it == object_.end()) return nullptr;
    if (it->is_null()) fail(quoted_key(key) + ": null is not a value; leave the key out for the default");
    return &*it;
  }

  [[noreturn]] void wrong_type(const char* key, const char* expected, const Json& value) const {
    fail(quoted_key(key) + ": expected " + expected + ", got " + shown(value));
  }

  std::string what_;
  Json object_;
};

}  // namespace

Part_options read_part_options(const char* text) {
  const Options_object object(text, "part options", {"symmetry_tolerance_degrees"});
  Part_options options;
  object.read("symmetry_tolerance_degrees", options.symmetry_tolerance_degrees);
  // Push_function refuses it too, but without the key's name.
  if (!(options.symmetry_tolerance_degrees >= 0 && options.symmetry_tolerance_degrees < 1))
    object.fail("\"symmetry_tolerance_degrees\" must lie in [0, 1) degrees");
  return options;
}

Fence_options read_fence_options(const char* text) {
  const Options_object object(text, "fence options",
                              {"min_fence_angle_degrees", "max_fence_angle_degrees", "fence_friction", "final_edge",
                               "unconstrained", "tail_lag_degrees", "min_tolerance_degrees",
                               "optimisation_precision_degrees", "max_fences", "max_states"});
  Fence_options o;
  object.read("min_fence_angle_degrees", o.min_fence_angle_degrees);
  object.read("max_fence_angle_degrees", o.max_fence_angle_degrees);
  object.read("fence_friction", o.fence_friction);
  object.read("final_edge", o.final_edge);
  object.read("unconstrained", o.unconstrained);
  object.read("tail_lag_degrees", o.tail_lag_degrees);
  object.read("min_tolerance_degrees", o.min_tolerance_degrees);
  object.read("optimisation_precision_degrees", o.optimisation_precision_degrees);
  object.read("max_fences", o.max_fences);
  object.read("max_states", o.max_states);
  return o;
}

Trap_options read_trap_options(const char* text) {
  const Options_object object(text, "trap options", {"orientation", "gap_only", "min_trap_angle_degrees"});
  Trap_options options;
  object.read("orientation", options.orientation);
  object.read("gap_only", options.gap_only);
  object.read("min_trap_angle_degrees", options.min_trap_angle_degrees);
  return options;
}

Fence_drawing_options read_fence_drawing_options(const char* text) {
  const Options_object object(text, "fence drawing options", {"belt_width"});
  Fence_drawing_options options;
  object.read("belt_width", options.belt_width);
  return options;
}

void read_trap_drawing_options(const char* text) { const Options_object object(text, "trap drawing options", {}); }

}  // namespace partfeed::c_api
