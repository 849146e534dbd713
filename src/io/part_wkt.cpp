// WKT part files: a single "POLYGON((x y, x y, ...))", the form CAD and GIS
// tools export. Hand-written rather than CGAL's WKT reader so that io stays
// free of CGAL and every coordinate goes through parse_rational exactly.

#include <cstddef>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "io/byte_order_mark.h"
#include "io/file_stem.h"
#include "io/quoted.h"
#include "partfeed/errors.h"
#include "partfeed/part_reader.h"

namespace partfeed {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

char to_upper(char c) { return c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c; }

class Wkt_reader {
 public:
  Wkt_reader(const std::string& text, const std::string& source, const Part_limits& limits)
      : text_(text), source_(source), limits_(limits) {}

  Part_description read() {
    skip_space();
    const std::size_t keyword_at = at_;
    const std::string keyword = word();
    if (keyword != "POLYGON") fail(keyword_at, "expected POLYGON, found " + found_word(keyword_at, keyword));
    skip_space();
    const std::size_t modifier_at = at_;
    const std::string modifier = word();
    if (modifier == "EMPTY") fail(modifier_at, "POLYGON EMPTY has no outline");
    if (!modifier.empty())
      fail(modifier_at, "only two-dimensional polygons (x y) are supported, found " +
                            io::quoted(text_.substr(modifier_at, modifier.size())));

    expect('(', "'(' after POLYGON");
    Part_description result;
    result.vertices = read_ring();
    skip_space();
    if (peek() == ',')
      fail(at_, "the polygon has inner rings (holes), which are not supported; give the outer ring only");
    expect(')', "')' to close the polygon");
    skip_space();
    if (at_ != text_.size()) fail(at_, "expected the end of the text after the polygon, found " + found());

    result.name = io::file_stem(source_);
    result.units = "mm";
    return result;
  }

 private:
  std::vector<Rational_point> read_ring() {
    expect('(', "'(' to open the outer ring");
    // A deque: Rational's move constructor is not noexcept, so a growing
    // vector would copy every coordinate on each reallocation.
    std::deque<Rational_point> ring;
    for (;;) {
      // One point beyond the limit may still be the closing repeat.
      if (ring.size() > limits_.max_vertices) too_many_vertices();
      Rational_point point;
      skip_space();
      point.x = number("the x coordinate of a point");
      const std::size_t after_x = at_;
      skip_space();
      if (at_ == after_x || peek() == ',' || peek() == ')')
        fail(at_, "expected white space and the y coordinate, found " + found());
      point.y = number("the y coordinate of a point");
      ring.push_back(std::move(point));
      skip_space();
      if (peek() == ',') {
        ++at_;
        continue;
      }
      if (peek() == ')') {
        ++at_;
        break;
      }
      fail(at_, "expected ',' or ')' after a point (points are x y, without z or m), found " + found());
    }
    // WKT repeats the first vertex to close the ring; Part wants each once.
    if (ring.size() >= 2 && ring.back() == ring.front()) ring.pop_back();
    if (ring.size() > limits_.max_vertices) too_many_vertices();
    std::vector<Rational_point> vertices;
    vertices.reserve(ring.size());
    while (!ring.empty()) {
      vertices.push_back(std::move(ring.front()));
      ring.pop_front();
    }
    return vertices;
  }

  [[noreturn]] void too_many_vertices() const {
    throw Limit_exceeded(source_ + ": more than " + std::to_string(limits_.max_vertices) +
                         " vertices (the limit is max_vertices)");
  }

  Rational number(const std::string& what) {
    const std::size_t begin = at_;
    while (at_ < text_.size() && !is_space(text_[at_]) && text_[at_] != ',' && text_[at_] != '(' && text_[at_] != ')')
      ++at_;
    if (at_ == begin) fail(begin, "expected " + what + ", found " + found());
    const std::string token = text_.substr(begin, at_ - begin);
    if (token.find('/') != std::string::npos)
      fail(begin, "fractions such as " + io::quoted(token) + " are not WKT; write a decimal or use a JSON part file");
    try {
      return parse_rational(token, limits_.max_coordinate_bits);
    } catch (const Limit_exceeded& e) {
      throw Limit_exceeded(location(begin) + e.what());
    } catch (const Parse_error& e) {
      throw Parse_error(location(begin) + e.what());
    }
  }

  // The letters at the cursor, upper-cased; digits and '_' keep a word like
  // "POLYGON2" from passing as "POLYGON".
  std::string word() {
    std::string result;
    while (at_ < text_.size() && (is_letter(text_[at_]) || (text_[at_] >= '0' && text_[at_] <= '9') || text_[at_] == '_'))
      result += to_upper(text_[at_++]);
    return result;
  }

  void expect(char c, const std::string& what) {
    skip_space();
    if (peek() != c) fail(at_, "expected " + what + ", found " + found());
    ++at_;
  }

  void skip_space() {
    while (at_ < text_.size() && is_space(text_[at_])) ++at_;
  }

  char peek() const { return at_ < text_.size() ? text_[at_] : '\0'; }

  std::string found() const {
    if (at_ == text_.size()) return "the end of the text";
    const auto byte = static_cast<unsigned char>(text_[at_]);
    if (byte > 0x20 && byte < 0x7f) return std::string("'") + text_[at_] + "'";
    return io::quoted(text_.substr(at_, 1));
  }

  std::string found_word(std::size_t at, const std::string& word) const {
    if (!word.empty()) return io::quoted(text_.substr(at, word.size()));
    return found();
  }

  std::string location(std::size_t at) const { return source_ + ": at character " + std::to_string(at + 1) + ": "; }

  [[noreturn]] void fail(std::size_t at, const std::string& message) const { throw Parse_error(location(at) + message); }

  const std::string& text_;
  const std::string& source_;
  const Part_limits& limits_;
  std::size_t at_ = 0;
};

}  // namespace

Part_description parse_part_wkt(const std::string& text, const std::string& source, const Part_limits& limits) {
  io::reject_byte_order_mark(text, source);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw Parse_error(source + ": is empty");
  return Wkt_reader(text, source, limits).read();
}

}  // namespace partfeed
