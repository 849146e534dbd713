partfeed_add_test(test_cli SOURCES run_command.cpp scratch_folder.cpp test_analyze.cpp test_fence_design_cli.cpp test_bad_input.cpp test_svg_output.cpp
  test_guillotine_trap_cli.cpp
  LIBRARIES nlohmann_json::nlohmann_json)
add_dependencies(test_cli fence_design guillotine_trap)
target_compile_definitions(test_cli PRIVATE
  FENCE_DESIGN_BINARY="$<TARGET_FILE:fence_design>"
  GUILLOTINE_TRAP_BINARY="$<TARGET_FILE:guillotine_trap>")
