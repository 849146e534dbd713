# The Python module's tests: one ctest per pytest file (python.test_part, ...),
# run by the interpreter the module was built for, against the build tree's
# package. The CLIs' paths are passed so that results can be compared with
# what the tools print; without the tools those comparisons are skipped.
set(python_test_environment
  PYTHONPATH=${CMAKE_BINARY_DIR}/python
  PARTFEED_DATA_DIR=${PROJECT_SOURCE_DIR}/data
  PARTFEED_TEST_DATA_DIR=${PROJECT_SOURCE_DIR}/tests/data
  PARTFEED_VERSION=${PROJECT_VERSION}
  # pytest would otherwise write .pytest_cache and __pycache__ into the source tree.
  PYTHONDONTWRITEBYTECODE=1)
if(PARTFEED_BUILD_APPS)
  list(APPEND python_test_environment
    FENCE_DESIGN_BINARY=$<TARGET_FILE:fence_design>
    GUILLOTINE_TRAP_BINARY=$<TARGET_FILE:guillotine_trap>)
endif()

# A build with tests must run these: no pytest is an error, not a skip.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE pytest_missing OUTPUT_QUIET ERROR_QUIET)
if(pytest_missing)
  message(FATAL_ERROR "partfeed: ${Python3_EXECUTABLE} has no pytest for the Python module's tests; install it "
                      "(Debian: python3-pytest, scripts/setup.sh), choose another interpreter with "
                      "-DPython3_EXECUTABLE=..., or build without the module (-DPARTFEED_BUILD_PYTHON=OFF)")
endif()

# pytest's --basetemp must be in an existing folder.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/scratch)
file(GLOB python_test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file IN LISTS python_test_files)
  get_filename_component(test_name ${test_file} NAME_WE)
  add_test(NAME python.${test_name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
            --basetemp=${CMAKE_CURRENT_BINARY_DIR}/scratch/${test_name} ${test_file})
  set_tests_properties(python.${test_name} PROPERTIES ENVIRONMENT "${python_test_environment}" TIMEOUT 600)
endforeach()

# The example script, on the seed's part, into a scratch folder of the build tree.
add_test(NAME python.example_design_part
  COMMAND ${CMAKE_COMMAND}
    -DPYTHON=${Python3_EXECUTABLE}
    -DSCRIPT=${PROJECT_SOURCE_DIR}/examples/python/design_part.py
    -DPART=${PROJECT_SOURCE_DIR}/data/parts/seed000_example.json
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/scratch/example_design_part
    -DEXPECTED=seed000_example_fences.svg$<SEMICOLON>seed000_example_trap.svg
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_example.cmake)
set_tests_properties(python.example_design_part PROPERTIES ENVIRONMENT "${python_test_environment}" TIMEOUT 600)

# docs/API.md's programs are the examples, and the outputs it shows are
# what they print (the C++ one as built against the installed package).
if(PARTFEED_INSTALL)
  add_test(NAME python.api_examples_in_docs
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_api_examples.py
            ${PROJECT_SOURCE_DIR}/docs/API.md ${PROJECT_SOURCE_DIR}
            ${PARTFEED_TEST_CONSUMER_BUILD}/example_cpp $<TARGET_FILE:example_design_part>)
  set_tests_properties(python.api_examples_in_docs PROPERTIES
    FIXTURES_REQUIRED consumer_built ENVIRONMENT "${python_test_environment}")
endif()

# The installed package (the install that tests/CMakeLists.txt makes for the
# consumer project), imported from the prefix alone.
if(PARTFEED_INSTALL)
  if(IS_ABSOLUTE "${python_install_dir}")
    message(STATUS "partfeed: the installed Python package is not tested (its directory is outside the prefix)")
  else()
    add_test(NAME python.installed_package
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/installed_package_check.py
              ${PARTFEED_TEST_INSTALL_PREFIX} ${PROJECT_SOURCE_DIR}/data/parts/seed000_example.json)
    set_tests_properties(python.installed_package PROPERTIES
      FIXTURES_REQUIRED partfeed_installed
      ENVIRONMENT "PYTHONPATH=${PARTFEED_TEST_INSTALL_PREFIX}/${python_install_dir};PYTHONDONTWRITEBYTECODE=1"
      PASS_REGULAR_EXPRESSION "designed and verified")
  endif()
endif()
