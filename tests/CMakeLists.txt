# Each test executable links Catch2's main and registers its cases with ctest.
add_library(partfeed_test_main STATIC support/catch_main.cpp)
target_link_libraries(partfeed_test_main PUBLIC Catch2::Catch2)

add_library(partfeed_test_support STATIC support/random_parts.cpp support/svg_inspection.cpp support/fuzz_findings.cpp)
target_include_directories(partfeed_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(partfeed_test_support PUBLIC partfeed_core partfeed_io partfeed_warnings)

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
add_subdirectory(c_api)

# The installed package, used as a plugin would use it (tests/consumer/):
# install this build into a scratch prefix, check what was installed, then
# configure, build and run a separate project against it.
if(PARTFEED_INSTALL)
  set(consumer_prefix ${PARTFEED_TEST_INSTALL_PREFIX})
  set(consumer_build ${PARTFEED_TEST_CONSUMER_BUILD})
  # An instrumented library needs instrumented programs.
  set(consumer_sanitize_flags)
  if(PARTFEED_SANITIZE)
    set(consumer_sanitize_flags -fsanitize=address,undefined)
  endif()
  # A clean prefix and consumer build every run, so that nothing a previous
  # build installed (a header since removed, cached flags) is tested.
  add_test(NAME consumer.clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${consumer_prefix} ${consumer_build})
  add_test(NAME consumer.install COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${consumer_prefix})
  add_test(NAME consumer.installed_package
           COMMAND ${CMAKE_COMMAND} -DPREFIX=${consumer_prefix} -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_installed_package.cmake)
  add_test(NAME consumer.configure
           COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/consumer -B ${consumer_build}
                   -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DCMAKE_PREFIX_PATH=${consumer_prefix}
                   -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                   -DPARTFEED_EXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples
                   "-DCMAKE_C_FLAGS=${consumer_sanitize_flags}" "-DCMAKE_CXX_FLAGS=${consumer_sanitize_flags}"
                   "-DCMAKE_EXE_LINKER_FLAGS=${consumer_sanitize_flags}")
  add_test(NAME consumer.build COMMAND ${CMAKE_COMMAND} --build ${consumer_build})
  set_tests_properties(consumer.clean PROPERTIES FIXTURES_SETUP partfeed_install_cleaned)
  set_tests_properties(consumer.install PROPERTIES FIXTURES_REQUIRED partfeed_install_cleaned FIXTURES_SETUP partfeed_installed)
  set_tests_properties(consumer.installed_package PROPERTIES FIXTURES_REQUIRED partfeed_installed)
  set_tests_properties(consumer.configure PROPERTIES FIXTURES_REQUIRED partfeed_installed FIXTURES_SETUP consumer_configured
                       ENVIRONMENT PKG_CONFIG_PATH=${consumer_prefix}/${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  set_tests_properties(consumer.build PROPERTIES FIXTURES_REQUIRED consumer_configured FIXTURES_SETUP consumer_built)
  foreach(program consumer_shared consumer_static consumer_pkg_config)
    add_test(NAME consumer.${program} COMMAND ${consumer_build}/${program} ${PARTFEED_DATA_DIR})
    set_tests_properties(consumer.${program} PROPERTIES FIXTURES_REQUIRED consumer_built
                         PASS_REGULAR_EXPRESSION "all checks passed")
  endforeach()
  add_test(NAME consumer.example_cpp COMMAND ${consumer_build}/example_cpp ${PARTFEED_DATA_DIR}/parts/seed000_example.json)
  set_tests_properties(consumer.example_cpp PROPERTIES FIXTURES_REQUIRED consumer_built
                       PASS_REGULAR_EXPRESSION "stable orientation [0-9]+; verified: yes\ntrap feeds orientation [0-9]+.*verified: yes")
  add_test(NAME consumer.pkg_config_static
           COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer/consumer.cpp
                   -DOUTPUT=${CMAKE_BINARY_DIR}/consumer/consumer_pkg_config_static -DDATA=${PARTFEED_DATA_DIR}
                   "-DFLAGS=${consumer_sanitize_flags}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/link_with_pkg_config_static.cmake)
  set_tests_properties(consumer.pkg_config_static PROPERTIES FIXTURES_REQUIRED partfeed_installed
                       ENVIRONMENT PKG_CONFIG_PATH=${consumer_prefix}/${CMAKE_INSTALL_LIBDIR}/pkgconfig
                       PASS_REGULAR_EXPRESSION "all checks passed")
  add_test(NAME consumer.example_c COMMAND ${consumer_build}/example_c ${PARTFEED_DATA_DIR}/parts/seed000_example.json)
  set_tests_properties(consumer.example_c PROPERTIES FIXTURES_REQUIRED consumer_built)
endif()
