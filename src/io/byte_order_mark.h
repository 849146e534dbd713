#pragma once
// Byte-order marks. nlohmann::json skips a UTF-8 BOM silently, and a UTF-16
// file would fail with a baffling "invalid literal"; both are refused up front
// with a message that says what to do, so a file reads the same in every tool.

#include <string>

#include "partfeed/errors.h"

namespace partfeed {
namespace io {

inline void reject_byte_order_mark(const std::string& text, const std::string& source) {
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0)
    throw Parse_error(source + ": starts with a UTF-8 byte-order mark; save the file without it");
  if (text.compare(0, 2, "\xFF\xFE") == 0 || text.compare(0, 2, "\xFE\xFF") == 0)
    throw Parse_error(source + ": is encoded as UTF-16; save it as UTF-8 without a byte-order mark");
}

}  // namespace io
}  // namespace partfeed
