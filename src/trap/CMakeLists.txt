add_library(partfeed_trap
  star_hull.cpp
  support_cones.cpp
  safe_width.cpp
  safe_function.cpp
  safety_sweep.cpp
  trap_design.cpp
  trap_check.cpp
)
add_library(partfeed::trap ALIAS partfeed_trap)
set_target_properties(partfeed_trap PROPERTIES EXPORT_NAME trap OUTPUT_NAME partfeed_trap)
target_include_directories(partfeed_trap PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
# star_hull.cpp is the one file here that includes the exact kernel.
target_link_libraries(partfeed_trap PUBLIC partfeed_core PRIVATE CGAL::CGAL $<BUILD_INTERFACE:partfeed_warnings>)
target_compile_definitions(partfeed_trap PRIVATE CGAL_LICENSE_ERROR)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(partfeed_trap PRIVATE -Wno-maybe-uninitialized)
endif()

if(PARTFEED_INSTALL)
  install(TARGETS partfeed_trap EXPORT partfeedTargets)
endif()
