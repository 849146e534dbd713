# libFuzzer harnesses; configured only with -DPARTFEED_FUZZ=ON and clang (the
# top-level CMakeLists.txt compiles the whole library with
# -fsanitize=fuzzer-no-link,address,undefined). Only these executables link
# libFuzzer's main. Run them through scripts/fuzz.sh; see fuzz/README.md.

foreach(harness fuzz_part_reader fuzz_fence_design fuzz_guillotine_trap)
  add_executable(${harness} ${harness}.cpp)
  target_link_libraries(${harness} PRIVATE partfeed_io partfeed_fence partfeed_trap partfeed_core partfeed_warnings)
  target_compile_options(${harness} PRIVATE -fsanitize=fuzzer)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
