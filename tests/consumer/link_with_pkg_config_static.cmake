# cmake -DCXX=... -DSOURCE=consumer.cpp -DOUTPUT=... -DDATA=... [-DFLAGS=...]
#       -P link_with_pkg_config_static.cmake   (PKG_CONFIG_PATH at the prefix)
#
# What the pkg-config file promises a build system that is not CMake: one
# compiler command with `pkg-config --cflags --libs partfeed-static` links the
# consumer against the static libraries (no libpartfeed_*.so needed at run
# time), and the program works.

execute_process(COMMAND pkg-config --cflags --libs partfeed-static
                OUTPUT_VARIABLE flags OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "pkg-config cannot find partfeed-static (PKG_CONFIG_PATH=$ENV{PKG_CONFIG_PATH})")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
separate_arguments(extra UNIX_COMMAND "${FLAGS}")
execute_process(COMMAND ${CXX} -std=c++17 ${extra} ${SOURCE} ${flags} -o ${OUTPUT} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "linking with pkg-config's partfeed-static flags failed: ${flags}")
endif()

execute_process(COMMAND readelf -d ${OUTPUT} OUTPUT_VARIABLE dynamic)
if(dynamic MATCHES "libpartfeed_")
  message(FATAL_ERROR "linked against a shared partfeed library:\n${dynamic}")
endif()

execute_process(COMMAND ${OUTPUT} ${DATA} OUTPUT_VARIABLE output ERROR_VARIABLE output RESULT_VARIABLE status)
message("${output}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the statically linked consumer failed")
endif()
