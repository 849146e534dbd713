#pragma once
// Output files of the command-line tools: checked before any work starts, and
// written whole or not at all, so that an interrupted or failed run never
// leaves a truncated drawing where a good one was.

#include <string>

namespace partfeed::cli {

// Throws partfeed::Error, naming `path`, when it cannot be written: its
// folder does not exist, is not a folder or is not writable, or `path` is a
// folder or some other non-regular file. Call before the work whose result
// goes there, so that a bad path fails fast.
void check_writable(const std::string& path);

// Writes `contents` to a temporary file beside `path` ("PATH.tmpXXXXXX"), then
// renames it onto `path` (replacing any file there). On failure the temporary
// file is removed and partfeed::Error is thrown, naming `path` and the reason.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace partfeed::cli
