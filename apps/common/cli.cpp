#include "common/cli.h"

#include <exception>
#include <iostream>
#include <new>

#include "partfeed/errors.h"

namespace partfeed::cli {

int run_guarded(const std::string& program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const partfeed::Error& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return bad_input;
  } catch (const std::bad_alloc&) {
    std::cerr << program << ": out of memory\n";
    return bad_input;
  } catch (const std::exception& e) {
    std::cerr << program << ": internal error: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace partfeed::cli
