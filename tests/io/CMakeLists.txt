partfeed_add_test(test_io
  SOURCES test_rational_text.cpp test_part_json.cpp test_part_wkt.cpp test_part_file.cpp test_fence_drawing.cpp
  LIBRARIES partfeed_io)
