#pragma once
// Loading part files in a command-line tool: warnings go to stderr.

#include <string>

#include "partfeed/part.h"

namespace partfeed::cli {

// load_part, printing each of the file's warnings on stderr as
// "warning: FILE: ...".
Part load_part_reporting_warnings(const std::string& path);

}  // namespace partfeed::cli
