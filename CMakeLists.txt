cmake_minimum_required(VERSION 3.20)
project(partfeed VERSION 0.1.0 DESCRIPTION "Designs fences and guillotine traps that orient parts" LANGUAGES C CXX)

include(CTest)

set(PARTFEED_IS_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(PARTFEED_IS_TOP_LEVEL ON)
endif()

option(PARTFEED_BUILD_TESTS "Build the test suite" ${PARTFEED_IS_TOP_LEVEL})
option(PARTFEED_BUILD_APPS "Build the command-line tools" ON)
option(PARTFEED_BUILD_BENCH "Build the benchmarks" ${PARTFEED_IS_TOP_LEVEL})
option(PARTFEED_INSTALL "Generate the install target" ${PARTFEED_IS_TOP_LEVEL})
option(PARTFEED_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PARTFEED_FUZZ "Build libFuzzer harnesses (clang)" OFF)
option(PARTFEED_BUILD_PYTHON "Build the Python module when Python and pybind11 are found" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(PARTFEED_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer harnesses (fuzz/, scripts/fuzz.sh): the whole library gets
# coverage instrumentation and ASan/UBSan; only the harnesses link libFuzzer.
if(PARTFEED_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PARTFEED_FUZZ needs clang (libFuzzer), e.g. CXX=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# CGAL's LGPL packages only, so that closed CAD plugins may link partfeed.
find_package(CGAL 5.0 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx gmp)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
find_package(nlohmann_json 3.9 REQUIRED)
if(PARTFEED_BUILD_APPS)
  find_package(CLI11 2.0 REQUIRED)
endif()

include(GNUInstallDirs)
include(cmake/partfeed_module.cmake)
# Where the tests install a copy of the build, to use it as a plugin would.
set(PARTFEED_TEST_INSTALL_PREFIX ${PROJECT_BINARY_DIR}/consumer/prefix)
set(PARTFEED_TEST_CONSUMER_BUILD ${PROJECT_BINARY_DIR}/consumer/build)

add_library(partfeed_warnings INTERFACE)
target_compile_options(partfeed_warnings INTERFACE -Wall -Wextra -Wpedantic)

# The version header is generated, so that the version lives in project() alone.
configure_file(include/partfeed/version.h.in ${PROJECT_BINARY_DIR}/include/partfeed/version.h @ONLY)

add_subdirectory(src)
if(PARTFEED_FUZZ)
  add_subdirectory(fuzz)
endif()
if(PARTFEED_BUILD_APPS)
  add_subdirectory(apps)
endif()
# Not in sanitizer builds: an instrumented extension cannot be loaded into
# an uninstrumented interpreter (the C++ underneath is covered by the rest).
if(PARTFEED_BUILD_PYTHON AND NOT PARTFEED_SANITIZE AND NOT PARTFEED_FUZZ)
  add_subdirectory(python)
endif()
if(PARTFEED_BUILD_TESTS AND BUILD_TESTING)
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_subdirectory(tests)
endif()
if(PARTFEED_BUILD_BENCH)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  add_subdirectory(bench)
endif()

if(PARTFEED_INSTALL)
  include(CMakePackageConfigHelpers)
  install(DIRECTORY include/partfeed DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN "*.in" EXCLUDE)
  install(FILES ${PROJECT_BINARY_DIR}/include/partfeed/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/partfeed)
  install(EXPORT partfeedTargets NAMESPACE partfeed:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/partfeed)
  configure_package_config_file(cmake/partfeedConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/partfeedConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/partfeed)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/partfeedConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/partfeedConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/partfeedConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/partfeed)

  file(RELATIVE_PATH PARTFEED_PC_PREFIX_FROM_PCFILEDIR /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
  string(REGEX REPLACE "/$" "" PARTFEED_PC_PREFIX_FROM_PCFILEDIR "${PARTFEED_PC_PREFIX_FROM_PCFILEDIR}")
  # Dependents before what they depend on, for linkers that read once.
  set(PARTFEED_PC_LIBS)
  set(PARTFEED_PC_STATIC_LIBS)
  foreach(module c_api io fence trap core)
    string(APPEND PARTFEED_PC_LIBS " -lpartfeed_${module}")
    string(APPEND PARTFEED_PC_STATIC_LIBS " \${libdir}/libpartfeed_${module}.a")
  endforeach()
  string(STRIP "${PARTFEED_PC_LIBS}" PARTFEED_PC_LIBS)
  string(STRIP "${PARTFEED_PC_STATIC_LIBS}" PARTFEED_PC_STATIC_LIBS)
  foreach(package partfeed partfeed-static)
    configure_file(cmake/${package}.pc.in ${CMAKE_CURRENT_BINARY_DIR}/${package}.pc @ONLY)
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${package}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  endforeach()
endif()
