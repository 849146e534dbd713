#pragma once
// Drawings take angles in degrees, as the reports print them; std::cos and
// std::sin want radians.

namespace partfeed {
namespace io {

constexpr double pi = 3.14159265358979323846;

constexpr double radians(double degrees) { return degrees * pi / 180.0; }

}  // namespace io
}  // namespace partfeed
