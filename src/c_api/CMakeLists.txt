# The C interface (include/partfeed/partfeed.h) over the other modules, for
# hosts that call C: opaque handles, JSON in and out, status codes.
partfeed_add_module(c_api
  SOURCES
    boundary.cpp
    options_json.cpp
    partfeed_c.cpp
  MODULES core fence trap io
  COMPILE_WITH nlohmann_json::nlohmann_json)
