#pragma once
// The default part name: the file name without its directory and extension,
// so that "parts/bracket.json" is called "bracket" in reports and drawings.

#include <string>

namespace partfeed {
namespace io {

inline std::string file_stem(const std::string& source) {
  const std::size_t slash = source.find_last_of("/\\");
  std::string base = slash == std::string::npos ? source : source.substr(slash + 1);
  const std::size_t dot = base.rfind('.');
  // A leading dot starts a hidden file's name, not an extension.
  if (dot != std::string::npos && dot > 0) base.erase(dot);
  return base;
}

}  // namespace io
}  // namespace partfeed
