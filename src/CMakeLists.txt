add_subdirectory(core)
add_subdirectory(trap)
add_subdirectory(fence)
add_subdirectory(io)
add_subdirectory(c_api)

# Every module: partfeed::partfeed (shared) and partfeed::partfeed_static.
add_library(partfeed INTERFACE)
add_library(partfeed_static INTERFACE)
add_library(partfeed::partfeed ALIAS partfeed)
add_library(partfeed::partfeed_static ALIAS partfeed_static)
target_link_libraries(partfeed INTERFACE
  partfeed_core_shared partfeed_fence_shared partfeed_trap_shared partfeed_io_shared partfeed_c_api_shared)
target_link_libraries(partfeed_static INTERFACE partfeed_core partfeed_fence partfeed_trap partfeed_io partfeed_c_api)
set_target_properties(partfeed PROPERTIES EXPORT_NAME partfeed)
set_target_properties(partfeed_static PROPERTIES EXPORT_NAME partfeed_static)

if(PARTFEED_INSTALL)
  install(TARGETS partfeed partfeed_static EXPORT partfeedTargets)
endif()
