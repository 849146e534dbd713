// JSON part files (docs/FORMATS.md), read through nlohmann::json's SAX
// interface. The DOM would store every number as a double; the SAX events
// still carry each number's text, which goes to parse_rational unchanged, so
// 0.1 in a file is exactly 1/10.
//
// The reader checks the schema while the events arrive, keeping only a stack
// of open containers: a million-vertex file needs no intermediate tree, the
// vertex limit is enforced before the excess is stored, and every message can
// name the JSON path of the offending value.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <exception>
#include <optional>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/byte_order_mark.h"
#include "io/file_stem.h"
#include "io/quoted.h"
#include "partfeed/errors.h"
#include "partfeed/part_reader.h"

namespace partfeed {
namespace {

using Json = nlohmann::json;

// Deeper nesting has no place in a part file; the cap keeps the container
// stack small whatever the input.
constexpr std::size_t max_depth = 256;

// What the schema expects of a value, from where it stands in the document.
enum class Role { document, top_level, name, units, vertex_list, vertex, center_of_mass, coordinate, ignored };

// A JSON scalar as it was written.
struct Scalar {
  enum class Kind { null, boolean, number, string };
  Kind kind;
  std::string text;  // a number's original text; a string's value
};

std::string describe(const Scalar& value) {
  return value.kind == Scalar::Kind::string ? io::quoted(value.text) : value.text;
}

bool is_identifier(const std::string& key) {
  if (key.empty() || (key[0] >= '0' && key[0] <= '9')) return false;
  for (char c : key)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

// nlohmann writes the C locale's decimal point into a number's text; a host
// program (a CAD plugin, say) may have set one that is not '.'. The lexer has
// already checked the JSON number grammar, so any other character is that
// decimal point.
std::string with_decimal_point(std::string text) {
  for (char& c : text)
    if (!((c >= '0' && c <= '9') || c == '+' || c == '-' || c == 'e' || c == 'E')) c = '.';
  return text;
}

// Invalid UTF-8 in nlohmann's "last read" excerpt must not reach a terminal.
std::string printable(const std::string& text) {
  std::string result;
  static const char* const hex = "0123456789abcdef";
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x80) {
      result += "\\x";
      result += hex[byte >> 4];
      result += hex[byte & 0xf];
    } else {
      result += c;
    }
  }
  return result;
}

// "[json.exception.parse_error.101] parse error at line 2, column 5: syntax
// error ..." becomes "(line 2, column 5): syntax error ...".
std::string syntax_error_detail(const std::string& what) {
  std::string detail = what;
  if (detail.compare(0, 1, "[") == 0) {
    const std::size_t close = detail.find("] ");
    if (close != std::string::npos) detail.erase(0, close + 2);
  }
  const std::string at_line = "parse error at line ";
  if (detail.compare(0, at_line.size(), at_line) == 0) {
    const std::size_t colon = detail.find(": ");
    if (colon != std::string::npos)
      return "(line " + detail.substr(at_line.size(), colon - at_line.size()) + "): " + printable(detail.substr(colon + 2));
  }
  return ": " + printable(detail);
}

class Part_json_reader final : public Json::json_sax_t {
 public:
  Part_json_reader(const std::string& source, const Part_limits& limits) : source_(source), limits_(limits) {}

  // The description, once sax_parse has succeeded.
  Part_description result() {
    if (!has_vertices_) throw Parse_error(source_ + ": missing key \"vertices\"");
    if (!has_name_) result_.name = io::file_stem(source_);
    if (!has_units_) result_.units = "mm";
    // Filled in a deque: Rational's move constructor is not noexcept, so a
    // growing vector would copy every coordinate on each reallocation.
    result_.vertices.reserve(vertices_.size());
    while (!vertices_.empty()) {
      result_.vertices.push_back(std::move(vertices_.front()));
      vertices_.pop_front();  // frees the deque as the vector fills
    }
    return std::move(result_);
  }

  // The error that stopped the parse. Errors are stored rather than thrown
  // from the callbacks so that no exception unwinds through nlohmann's parser.
  [[noreturn]] void rethrow_error() const {
    if (error_) std::rethrow_exception(error_);
    throw Parse_error(source_ + ": invalid JSON");
  }

  bool null() override { return scalar({Scalar::Kind::null, "null"}); }
  bool boolean(bool value) override { return scalar({Scalar::Kind::boolean, value ? "true" : "false"}); }
  bool number_integer(number_integer_t value) override {
    return scalar({Scalar::Kind::number, std::to_string(value)});
  }
  bool number_unsigned(number_unsigned_t value) override {
    return scalar({Scalar::Kind::number, std::to_string(value)});
  }
  // Integers beyond 64 bits also arrive here, with their full text.
  bool number_float(number_float_t, const string_t& text) override {
    return scalar({Scalar::Kind::number, with_decimal_point(text)});
  }
  bool string(string_t& value) override { return scalar({Scalar::Kind::string, std::move(value)}); }
  bool binary(binary_t&) override { return fail<Parse_error>("", "binary values are not JSON"); }

  bool start_object(std::size_t) override { return open(true); }
  bool start_array(std::size_t) override { return open(false); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& key) override {
    Frame& frame = stack_.back();
    if (!frame.keys.insert(key).second) return fail<Parse_error>(path(stack_.size() - 1), "duplicate key " + io::quoted(key));
    if (frame.role == Role::top_level && role_of_key(key) == Role::ignored)
      result_.warnings.push_back(source_ + ": unknown key " + io::quoted(key) + " ignored");
    frame.key = std::move(key);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token, const nlohmann::detail::exception& ex) override {
    // 406: a number beyond the range of a double. The text would be exact to
    // us, but nlohmann refuses it before passing it on; a string works.
    if (ex.id == 406) {
      begin_value();
      const std::string number = printable(last_token);
      return fail<Parse_error>(here(), "the number " + number +
                                           " is beyond the range of JSON numbers this reader accepts (about 1.8e308); "
                                           "write it as a string, \"" + number + "\"");
    }
    error_ = std::make_exception_ptr(
        Parse_error(source_ + ": invalid JSON at byte " + std::to_string(position) + " " + syntax_error_detail(ex.what())));
    return false;
  }

 private:
  struct Frame {
    Role role;
    bool is_object;
    std::size_t count = 0;                 // array elements begun so far
    std::string key;                       // an object's current key
    std::unordered_set<std::string> keys;  // an object's keys so far
  };

  static Role role_of_key(const std::string& key) {
    if (key == "name") return Role::name;
    if (key == "units") return Role::units;
    if (key == "vertices") return Role::vertex_list;
    if (key == "center_of_mass") return Role::center_of_mass;
    return Role::ignored;
  }

  // The role of the value about to begin.
  Role next_role() const {
    if (stack_.empty()) return Role::document;
    const Frame& frame = stack_.back();
    switch (frame.role) {
      case Role::top_level:
        return role_of_key(frame.key);
      case Role::vertex_list:
        return Role::vertex;
      case Role::vertex:
      case Role::center_of_mass:
        return frame.count < 2 ? Role::coordinate : Role::ignored;
      default:
        return Role::ignored;
    }
  }

  // Counts array elements as they begin, so the vertex limit stops a huge
  // file before the excess is stored.
  bool begin_value() {
    if (stack_.empty() || stack_.back().is_object) return true;
    Frame& frame = stack_.back();
    ++frame.count;
    if (frame.role == Role::vertex_list && frame.count > limits_.max_vertices)
      return fail<Limit_exceeded>("vertices", "more than " + std::to_string(limits_.max_vertices) +
                                                  " vertices (the limit is max_vertices)");
    return true;
  }

  // The JSON path, e.g. "vertices[3][1]", of the current value inside the
  // first `depth` open containers.
  std::string path(std::size_t depth) const {
    std::string result;
    for (std::size_t i = 0; i < depth; ++i) {
      const Frame& frame = stack_[i];
      if (!frame.is_object) {
        result += "[" + std::to_string(frame.count - 1) + "]";
      } else if (is_identifier(frame.key)) {
        result += (result.empty() ? "" : ".") + frame.key;
      } else {
        result += "[" + io::quoted(frame.key, 1000) + "]";
      }
    }
    return result;
  }

  template <class Exception>
  bool fail(const std::string& path, const std::string& message) {
    error_ = std::make_exception_ptr(Exception(source_ + ": " + (path.empty() ? "" : path + ": ") + message));
    return false;
  }

  // The path of the current value, built only for a message: most values
  // never need it.
  std::string here() const { return path(stack_.size()); }

  bool scalar(Scalar value) {
    const Role role = next_role();
    if (!begin_value()) return false;
    switch (role) {
      case Role::document:
        return fail<Parse_error>("", "expected a JSON object at the top level, got " + describe(value));
      case Role::name:
      case Role::units:
        if (value.kind != Scalar::Kind::string) return fail<Parse_error>(here(), "expected a string, got " + describe(value));
        (role == Role::name ? result_.name : result_.units) = std::move(value.text);
        (role == Role::name ? has_name_ : has_units_) = true;
        return true;
      case Role::vertex_list:
        return fail<Parse_error>(here(), "expected a list of [x, y] pairs, got " + describe(value));
      case Role::vertex:
      case Role::center_of_mass:
        return fail<Parse_error>(here(), "expected a pair [x, y], got " + describe(value));
      case Role::coordinate:
        return coordinate(value);
      default:
        return true;
    }
  }

  bool coordinate(const Scalar& value) {
    if (value.kind != Scalar::Kind::number && value.kind != Scalar::Kind::string)
      return fail<Parse_error>(here(), "expected a number or a numeric string, got " + describe(value));
    try {
      (stack_.back().count == 1 ? point_->x : point_->y) = parse_rational(value.text, limits_.max_coordinate_bits);
    } catch (const Limit_exceeded& e) {
      return fail<Limit_exceeded>(here(), e.what());
    } catch (const Parse_error& e) {
      return fail<Parse_error>(here(), e.what());
    }
    return true;
  }

  bool open(bool is_object) {
    const Role role = next_role();
    if (!begin_value()) return false;
    if (stack_.size() == max_depth)
      return fail<Limit_exceeded>(path(1), "nested deeper than " + std::to_string(max_depth) + " levels");  // a full path would be huge
    const std::string got = is_object ? "an object" : "a list";
    switch (role) {
      case Role::document:
        if (!is_object) return fail<Parse_error>("", "expected a JSON object at the top level, got " + got);
        return push(Role::top_level, true);
      case Role::name:
      case Role::units:
        return fail<Parse_error>(here(), "expected a string, got " + got);
      case Role::vertex_list:
        if (is_object) return fail<Parse_error>(here(), "expected a list of [x, y] pairs, got " + got);
        has_vertices_ = true;
        return push(role, false);
      case Role::vertex:
      case Role::center_of_mass:
        if (is_object) return fail<Parse_error>(here(), "expected a pair [x, y], got " + got);
        if (role == Role::vertex) {
          vertices_.emplace_back();
          point_ = &vertices_.back();
        } else {
          point_ = &center_of_mass_;
        }
        return push(role, false);
      case Role::coordinate:
        return fail<Parse_error>(here(), "expected a number or a numeric string, got " + got);
      default:
        return push(Role::ignored, is_object);
    }
  }

  bool push(Role role, bool is_object) {
    stack_.push_back(Frame{role, is_object, 0, {}, {}});
    return true;
  }

  bool close() {
    Frame& frame = stack_.back();
    if (frame.role == Role::vertex || frame.role == Role::center_of_mass) {
      if (frame.count != 2)
        return fail<Parse_error>(path(stack_.size() - 1), "expected a pair [x, y], got " + std::to_string(frame.count) +
                                                               (frame.count == 1 ? " value" : " values"));
      if (frame.role == Role::center_of_mass) result_.center_of_mass = std::move(center_of_mass_);
    }
    stack_.pop_back();
    return true;
  }

  const std::string& source_;
  const Part_limits& limits_;
  std::vector<Frame> stack_;
  std::deque<Rational_point> vertices_;
  Rational_point center_of_mass_;
  Rational_point* point_ = nullptr;  // the pair being read
  Part_description result_;
  bool has_name_ = false;
  bool has_units_ = false;
  bool has_vertices_ = false;
  std::exception_ptr error_;
};

}  // namespace

Part_description parse_part_json(const std::string& text, const std::string& source, const Part_limits& limits) {
  io::reject_byte_order_mark(text, source);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw Parse_error(source + ": is empty");
  Part_json_reader reader(source, limits);
  if (!Json::sax_parse(text, &reader)) reader.rethrow_error();
  return reader.result();
}

}  // namespace partfeed
