# The C interface called from C (C99, no C++ in the program), linked against
# the shared library as a plugin host would be. One ctest per case.
add_executable(test_c_api test_c_api.c)
set_target_properties(test_c_api PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
find_package(Threads REQUIRED)
target_link_libraries(test_c_api PRIVATE partfeed::c_api Threads::Threads partfeed_warnings)
target_compile_definitions(test_c_api PRIVATE PARTFEED_DATA_DIR="${PARTFEED_DATA_DIR}")

foreach(case
    version status_names
    fence_seed fence_options fence_no_design fence_limit_exceeded fence_svg
    trap_seed trap_no_trap analysis part_from_text warnings
    invalid_part parse_error missing_file limit_exceeded
    unknown_option wrong_option_type malformed_options option_out_of_range
    null_arguments free_null last_error part_freed_first threads)
  add_test(NAME c_api.${case} COMMAND test_c_api ${case})
endforeach()

# The same JSON as the tools, for the same part and options. CLI_ARGS: the
# tool's flags, separated by "|"; OPTIONS: the same as an options JSON.
function(partfeed_c_api_same_as_cli name tool mode part cli_args)
  set(options)
  if(ARGC GREATER 5)
    set(options "-DOPTIONS=${ARGV5}")
  endif()
  add_test(NAME c_api.same_as_cli.${name}
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:${tool}> "-DCLI_ARGS=${cli_args}" -DPROGRAM=$<TARGET_FILE:test_c_api>
      -DMODE=${mode} -DPART=${PARTFEED_DATA_DIR}/parts/${part} ${options}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_with_cli.cmake)
endfunction()

if(TARGET fence_design AND TARGET guillotine_trap)
  partfeed_c_api_same_as_cli(analysis fence_design print_analysis_json seed000_example.json "--analyze")
  partfeed_c_api_same_as_cli(fence_seed fence_design print_fence_json seed000_example.json "")
  partfeed_c_api_same_as_cli(fence_options fence_design print_fence_json seed000_example.json
    "--max-fence-angle|60|--min-tolerance|5" "{\"max_fence_angle_degrees\": 60, \"min_tolerance_degrees\": 5}")
  partfeed_c_api_same_as_cli(fence_no_design fence_design print_fence_json seed000_example.json
    "--min-tolerance|60" "{\"min_tolerance_degrees\": 60}")
  # A hexagon: the default fence limit grows with the stable orientations.
  partfeed_c_api_same_as_cli(fence_hexagon fence_design print_fence_json hexagon.json "")
  partfeed_c_api_same_as_cli(trap_seed guillotine_trap print_trap_json seed000_example.json "")
  partfeed_c_api_same_as_cli(trap_options guillotine_trap print_trap_json seed000_example.json
    "--orientation|1|--min-trap-angle|20" "{\"orientation\": 1, \"min_trap_angle_degrees\": 20}")
  partfeed_c_api_same_as_cli(trap_gap guillotine_trap print_trap_json seed000_example.json
    "--gap" "{\"gap_only\": true}")
  partfeed_c_api_same_as_cli(trap_rectangle guillotine_trap print_trap_json rectangle_2x1.json "")
endif()

# The example of docs/API.md, built and run, so that the documentation's
# program is known to compile and work.
add_executable(example_design_part ${PROJECT_SOURCE_DIR}/examples/c/design_part.c)
set_target_properties(example_design_part PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(example_design_part PRIVATE partfeed::c_api partfeed_warnings)
add_test(NAME c_api.example_design_part COMMAND example_design_part ${PARTFEED_DATA_DIR}/parts/seed000_example.json)
