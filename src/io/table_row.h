#pragma once
// Rows of the text reports, printf-formatted into a string as long as the
// row needs: a row can carry an exact normal of thousands of digits or a
// list of hundreds of orientations, which a fixed buffer would cut short.

#include <cstdarg>
#include <cstdio>
#include <string>
#include <vector>

namespace partfeed {

#if defined(__GNUC__) || defined(__clang__)
__attribute__((format(printf, 1, 2)))
#endif
inline std::string table_row(const char* format, ...) {
  va_list arguments;
  va_start(arguments, format);
  va_list second_pass;
  va_copy(second_pass, arguments);
  const int length = std::vsnprintf(nullptr, 0, format, arguments);
  va_end(arguments);
  std::string row(length > 0 ? static_cast<std::size_t>(length) : 0, '\0');
  if (length > 0) std::vsnprintf(row.data(), row.size() + 1, format, second_pass);
  va_end(second_pass);
  return row;
}

// Orientation indices as the tables list them: "1, 3, 4".
inline std::string orientation_list(const std::vector<int>& indices) {
  std::string list;
  for (int k : indices) list += (list.empty() ? "" : ", ") + std::to_string(k);
  return list;
}

}  // namespace partfeed
