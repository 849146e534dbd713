add_subdirectory(core)
add_subdirectory(trap)
add_subdirectory(io)
add_subdirectory(fence)

add_library(partfeed INTERFACE)
add_library(partfeed::partfeed ALIAS partfeed)
target_link_libraries(partfeed INTERFACE partfeed_core partfeed_io partfeed_fence partfeed_trap)
set_target_properties(partfeed PROPERTIES EXPORT_NAME partfeed)

if(PARTFEED_INSTALL)
  install(TARGETS partfeed EXPORT partfeedTargets)
endif()
