# A project outside partfeed, configured against an installed copy (the
# ctest cases in tests/CMakeLists.txt install the build into a scratch prefix
# and point CMAKE_PREFIX_PATH and PKG_CONFIG_PATH at it). It builds the same
# consumer three ways: through the CMake package with the shared and with the
# static libraries, and through pkg-config; and it builds the examples in
# examples/ that docs/API.md shows.
cmake_minimum_required(VERSION 3.20)
project(partfeed_consumer LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(PARTFEED_EXAMPLES_DIR "" CACHE PATH "partfeed's examples/ folder")

find_package(partfeed 0.1 CONFIG REQUIRED)

add_executable(consumer_shared consumer.cpp)
target_link_libraries(consumer_shared PRIVATE partfeed::partfeed)

add_executable(consumer_static consumer.cpp)
target_link_libraries(consumer_static PRIVATE partfeed::partfeed_static)

find_package(PkgConfig REQUIRED)
pkg_check_modules(PARTFEED_PC REQUIRED IMPORTED_TARGET partfeed)
add_executable(consumer_pkg_config consumer.cpp)
target_link_libraries(consumer_pkg_config PRIVATE PkgConfig::PARTFEED_PC)

# The C++ example needs only the modules it uses.
add_executable(example_cpp ${PARTFEED_EXAMPLES_DIR}/cpp/design_part.cpp)
target_link_libraries(example_cpp PRIVATE partfeed::fence partfeed::trap partfeed::io)

# The C example: a C program, linked against the C interface alone.
add_executable(example_c ${PARTFEED_EXAMPLES_DIR}/c/design_part.c)
set_target_properties(example_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(example_c PRIVATE partfeed::c_api)

foreach(program consumer_shared consumer_static consumer_pkg_config example_cpp example_c)
  target_compile_options(${program} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endforeach()
