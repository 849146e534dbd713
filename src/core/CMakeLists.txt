add_library(partfeed_core
  direction.cpp
  arc.cpp
  convex_hull.cpp
  outline_checks.cpp
  part.cpp
  push_function.cpp
  version.cpp
)
add_library(partfeed::core ALIAS partfeed_core)
set_target_properties(partfeed_core PROPERTIES EXPORT_NAME core OUTPUT_NAME partfeed_core)
target_include_directories(partfeed_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(partfeed_core PUBLIC PkgConfig::GMPXX PRIVATE CGAL::CGAL $<BUILD_INTERFACE:partfeed_warnings>)
target_compile_definitions(partfeed_core PRIVATE CGAL_LICENSE_ERROR)
# GCC 12 reports -Wmaybe-uninitialized inside CGAL 5.5's Epic_converter
# (std::pair of an optional-like direction) once it is inlined into the
# kernel's filtered predicates at -O2; the warning is a false positive in
# CGAL's header, not in partfeed, so it is silenced for this target only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(partfeed_core PRIVATE -Wno-maybe-uninitialized)
endif()

if(PARTFEED_INSTALL)
  install(TARGETS partfeed_core EXPORT partfeedTargets)
endif()
