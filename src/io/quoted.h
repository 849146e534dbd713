#pragma once
// How input text appears inside error messages: in double quotes, and cut
// short, because a rejected "number" may be a megabyte of digits and the
// message must still fit on a terminal line.

#include <cstddef>
#include <string>
#include <string_view>

namespace partfeed {
namespace io {

inline std::string quoted(std::string_view text, std::size_t max_length = 40) {
  std::string result = "\"";
  const bool cut = text.size() > max_length;
  std::size_t length = cut ? max_length : text.size();
  // Cut between characters, not inside a UTF-8 sequence.
  while (cut && length > 0 && (static_cast<unsigned char>(text[length]) & 0xC0) == 0x80) --length;
  for (char c : text.substr(0, length)) {
    // Control characters would garble the terminal; show them as escapes.
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      static const char* const hex = "0123456789abcdef";
      result += "\\x";
      result += hex[(static_cast<unsigned char>(c) >> 4) & 0xf];
      result += hex[static_cast<unsigned char>(c) & 0xf];
    } else if (c == '"' || c == '\\') {
      result += '\\';
      result += c;
    } else {
      result += c;
    }
  }
  if (cut) result += "...";
  result += '"';
  if (cut) result += " (" + std::to_string(text.size()) + " bytes)";
  return result;
}

}  // namespace io
}  // namespace partfeed
