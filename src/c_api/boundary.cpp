#include "c_api/boundary.h"

#include <cstdlib>

namespace partfeed::c_api {
namespace {

thread_local std::string last_error_text;
// Set when storing a message failed for want of memory: the caller still
// learns something.
thread_local const char* last_error_fallback = nullptr;

}  // namespace

void set_last_error(const char* message) noexcept {
  try {
    last_error_text = message;
    last_error_fallback = nullptr;
  } catch (...) {
    last_error_fallback = "out of memory (while storing an error message)";
  }
}

void clear_last_error() noexcept {
  last_error_text.clear();
  last_error_fallback = nullptr;
}

const char* last_error() noexcept { return last_error_fallback ? last_error_fallback : last_error_text.c_str(); }

char* copy_string(const std::string& text) {
  // malloc, so that partfeed_string_free is a plain free() in this library's
  // C runtime, whatever the host's allocator.
  char* copy = static_cast<char*>(std::malloc(text.size() + 1));
  if (copy == nullptr) throw std::bad_alloc();
  std::memcpy(copy, text.c_str(), text.size() + 1);
  return copy;
}

}  // namespace partfeed::c_api
