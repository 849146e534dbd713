#pragma once
// Crossing the C boundary: no exception may unwind into a C caller, so every
// entry point runs its body under `guarded`, which turns each exception into
// a status code and the thread's last error message.

#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

#include "partfeed/errors.h"
#include "partfeed/partfeed.h"

namespace partfeed::c_api {

// A call the C interface itself refuses (a NULL pointer, a request the
// handle cannot serve): PARTFEED_INVALID_ARGUMENT. Distinct from
// std::invalid_argument, which inside the library means a broken
// precondition, an internal error.
class Invalid_argument : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws Invalid_argument naming the parameter when `pointer` is NULL.
inline void require(const void* pointer, const char* parameter) {
  if (pointer == nullptr) throw Invalid_argument(std::string(parameter) + " is NULL");
}

void set_last_error(const char* message) noexcept;
void clear_last_error() noexcept;
const char* last_error() noexcept;

// A copy of `text` that the caller frees with partfeed_string_free. Throws
// std::bad_alloc.
char* copy_string(const std::string& text);

// Runs `body` (returning a partfeed_status) and maps what it throws.
template <class Body>
partfeed_status guarded(Body&& body) noexcept {
  const auto failure = [](partfeed_status status, const char* message) noexcept {
    set_last_error(message);
    return status;
  };
  try {
    const partfeed_status status = body();
    clear_last_error();
    return status;
  } catch (const Parse_error& e) {
    return failure(PARTFEED_PARSE_ERROR, e.what());
  } catch (const Invalid_part& e) {
    return failure(PARTFEED_INVALID_PART, e.what());
  } catch (const Invalid_option& e) {
    return failure(PARTFEED_INVALID_OPTION, e.what());
  } catch (const Limit_exceeded& e) {
    return failure(PARTFEED_LIMIT_EXCEEDED, e.what());
  } catch (const Invalid_argument& e) {
    return failure(PARTFEED_INVALID_ARGUMENT, e.what());
  } catch (const std::bad_alloc&) {
    return failure(PARTFEED_OUT_OF_MEMORY, "out of memory");
  } catch (const std::exception& e) {
    // Building the message may itself run out of memory.
    try {
      return failure(PARTFEED_INTERNAL_ERROR, ("internal error: " + std::string(e.what())).c_str());
    } catch (...) {
      return failure(PARTFEED_INTERNAL_ERROR, "internal error");
    }
  } catch (...) {
    return failure(PARTFEED_INTERNAL_ERROR, "internal error: an exception of unknown type");
  }
}

}  // namespace partfeed::c_api
