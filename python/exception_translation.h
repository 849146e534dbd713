#pragma once
// partfeed's C++ exceptions (partfeed/errors.h) raised in Python as the
// classes of the pure-Python module partfeed.errors, with the same message.

namespace partfeed::python {

// Registers the translation: Parse_error raises partfeed.ParseError,
// Invalid_part InvalidPart, Invalid_option InvalidOption, Limit_exceeded
// LimitExceeded, any other partfeed::Error partfeed.Error. The classes are
// looked up by name when an exception is translated (importing
// partfeed.errors if need be), so that they are defined, and documented, in
// Python, where their users read them.
void register_exception_translation();

}  // namespace partfeed::python
