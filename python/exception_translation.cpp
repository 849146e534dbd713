#include "exception_translation.h"

#include <pybind11/pybind11.h>

#include "partfeed/errors.h"

namespace py = pybind11;

namespace partfeed::python {

namespace {

void raise(const char* class_name, const std::exception& e) {
  const py::object type = py::module_::import("partfeed.errors").attr(class_name);
  PyErr_SetString(type.ptr(), e.what());
}

}  // namespace

void register_exception_translation() {
  py::register_exception_translator([](std::exception_ptr thrown) {
    if (!thrown) return;
    // Most derived first: every partfeed exception is also a partfeed::Error.
    try {
      std::rethrow_exception(thrown);
    } catch (const Parse_error& e) {
      raise("ParseError", e);
    } catch (const Invalid_part& e) {
      raise("InvalidPart", e);
    } catch (const Invalid_option& e) {
      raise("InvalidOption", e);
    } catch (const Limit_exceeded& e) {
      raise("LimitExceeded", e);
    } catch (const Error& e) {
      raise("Error", e);
    }
    // Anything else falls through to pybind11's own translations
    // (std::invalid_argument to ValueError, std::bad_alloc to MemoryError, ...).
  });
}

}  // namespace partfeed::python
