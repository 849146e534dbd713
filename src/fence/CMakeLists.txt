add_library(partfeed_fence
  belt_model.cpp
  arc_geometry.cpp
  fence_search.cpp
  fence_design.cpp
  fence_verifier.cpp
  fence_noise.cpp
)
add_library(partfeed::fence ALIAS partfeed_fence)
set_target_properties(partfeed_fence PROPERTIES EXPORT_NAME fence OUTPUT_NAME partfeed_fence)
target_include_directories(partfeed_fence PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(partfeed_fence PUBLIC partfeed_core PRIVATE $<BUILD_INTERFACE:partfeed_warnings>)

if(PARTFEED_INSTALL)
  install(TARGETS partfeed_fence EXPORT partfeedTargets)
endif()
