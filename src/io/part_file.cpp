// Part files on disk: reading the bytes, choosing the format, and naming the
// file in every message so that a batch run says which file is at fault.

#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <utility>

#include "partfeed/errors.h"
#include "partfeed/part.h"
#include "partfeed/part_reader.h"

namespace partfeed {
namespace {

std::string error_text(int error_number) { return std::error_code(error_number, std::generic_category()).message(); }

std::string read_file(const std::string& path) {
  // fopen succeeds on a directory on POSIX systems; only the read fails,
  // with a less helpful message.
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) throw Parse_error(path + " is a directory");

  errno = 0;
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw Parse_error("cannot open " + path + ": " + error_text(errno));
  std::string text;
  char buffer[1 << 16];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) text.append(buffer, got);
  if (std::ferror(file.get())) throw Parse_error("cannot read " + path + ": " + error_text(errno));
  return text;
}

bool starts_with_polygon(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t\r\n\f\v");
  if (first == std::string::npos) return false;
  static const char keyword[] = "POLYGON";
  for (std::size_t i = 0; keyword[i] != '\0'; ++i) {
    if (first + i >= text.size()) return false;
    char c = text[first + i];
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
    if (c != keyword[i]) return false;
  }
  return true;
}

}  // namespace

Part_description parse_part_text(const std::string& text, const std::string& source, const Part_limits& limits) {
  return starts_with_polygon(text) ? parse_part_wkt(text, source, limits) : parse_part_json(text, source, limits);
}

Part_description read_part_description(const std::string& path, const Part_limits& limits) {
  return parse_part_text(read_file(path), path, limits);
}

Part part_from_description(Part_description description, const std::string& source, const Part_limits& limits) {
  // Part's messages name vertices but not where they came from.
  try {
    return Part(std::move(description.vertices), std::move(description.center_of_mass), std::move(description.name),
                limits);
  } catch (const Invalid_part& e) {
    throw Invalid_part(source + ": " + e.what());
  } catch (const Limit_exceeded& e) {
    throw Limit_exceeded(source + ": " + e.what());
  }
}

Part load_part(const std::string& path, const Part_limits& limits, std::vector<std::string>* warnings) {
  Part_description description = read_part_description(path, limits);
  if (warnings)
    for (const auto& w : description.warnings) warnings->push_back(w);
  return part_from_description(std::move(description), path, limits);
}

}  // namespace partfeed
