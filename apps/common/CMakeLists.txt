add_library(partfeed_cli_common STATIC cli.cpp analyze.cpp load.cpp atomic_file.cpp part_options.cpp)
target_include_directories(partfeed_cli_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(partfeed_cli_common PUBLIC partfeed_core partfeed_io CLI11::CLI11 PRIVATE partfeed_warnings)
