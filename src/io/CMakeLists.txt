partfeed_add_module(io
  SOURCES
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
  MODULES core fence trap
  COMPILE_WITH nlohmann_json::nlohmann_json)
