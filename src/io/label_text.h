#pragma once
// Numbers as drawings label them: short enough to read at a glance.

#include <string>

namespace partfeed {
namespace io {

// A length for people: about four significant digits, no trailing zeros.
std::string length_text(double value);

// An angle with one decimal and the degree sign.
std::string degrees_text(double value);

}  // namespace io
}  // namespace partfeed
