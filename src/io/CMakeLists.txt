add_library(partfeed_io
  rational_text.cpp
  part_json.cpp
  part_wkt.cpp
  part_file.cpp
  analysis_report.cpp
  fence_report.cpp
  svg_writer.cpp
  svg_arrow.cpp
  label_text.cpp
  function_plot.cpp
  part_outline_drawing.cpp
  fence_drawing.cpp
  trap_report.cpp
  trap_drawing.cpp
)
add_library(partfeed::io ALIAS partfeed_io)
set_target_properties(partfeed_io PROPERTIES EXPORT_NAME io OUTPUT_NAME partfeed_io)
target_include_directories(partfeed_io PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(partfeed_io PUBLIC partfeed_core partfeed_fence partfeed_trap PRIVATE nlohmann_json::nlohmann_json $<BUILD_INTERFACE:partfeed_warnings>)

if(PARTFEED_INSTALL)
  install(TARGETS partfeed_io EXPORT partfeedTargets)
endif()
