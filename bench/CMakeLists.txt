# Benchmarks are plain programs that print Markdown tables (docs/PERFORMANCE.md).
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE partfeed_io partfeed_core Eigen3::Eigen partfeed_warnings)
# The report names the build type it was measured in.
target_compile_definitions(bench_core PRIVATE PARTFEED_BUILD_TYPE="$<CONFIG>")

# Only checks that the benchmark runs; no test ever asserts on a timing.
if(BUILD_TESTING)
  add_test(NAME bench_core_smoke COMMAND bench_core --quick)
endif()

add_executable(bench_fence bench_fence.cpp)
target_link_libraries(bench_fence PRIVATE partfeed_fence partfeed_io partfeed_core Eigen3::Eigen partfeed_warnings)
target_compile_definitions(bench_fence PRIVATE PARTFEED_BUILD_TYPE="$<CONFIG>"
                                               PARTFEED_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
if(BUILD_TESTING)
  add_test(NAME bench_fence_smoke COMMAND bench_fence --quick)
endif()

add_executable(bench_trap bench_trap.cpp)
target_link_libraries(bench_trap PRIVATE partfeed_trap partfeed_io partfeed_core Eigen3::Eigen partfeed_warnings)
# The brute-force sweep's own cost is timed too (an internal header).
target_include_directories(bench_trap PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(bench_trap PRIVATE PARTFEED_BUILD_TYPE="$<CONFIG>")
if(BUILD_TESTING)
  add_test(NAME bench_trap_smoke COMMAND bench_trap --quick)
endif()
