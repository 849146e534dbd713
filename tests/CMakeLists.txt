# Each test executable links Catch2's main and registers its cases with ctest.
add_library(partfeed_test_main STATIC support/catch_main.cpp)
target_link_libraries(partfeed_test_main PUBLIC Catch2::Catch2)

add_library(partfeed_test_support STATIC support/random_parts.cpp support/svg_inspection.cpp)
target_include_directories(partfeed_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(partfeed_test_support PUBLIC partfeed_core partfeed_warnings)

set(PARTFEED_DATA_DIR ${PROJECT_SOURCE_DIR}/data)
set(PARTFEED_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

function(partfeed_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE partfeed_test_main partfeed_test_support partfeed_warnings ${ARG_LIBRARIES})
  target_compile_definitions(${name} PRIVATE
    PARTFEED_DATA_DIR="${PARTFEED_DATA_DIR}" PARTFEED_TEST_DATA_DIR="${PARTFEED_TEST_DATA_DIR}")
  catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(fence)
add_subdirectory(trap)
if(PARTFEED_BUILD_APPS)
  add_subdirectory(cli)
endif()
