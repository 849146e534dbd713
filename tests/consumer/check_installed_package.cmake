# cmake -DPREFIX=... -DLIBDIR=... -P check_installed_package.cmake
#
# What a plugin author gets from the install, beyond "it compiles":
# - the public headers include neither CGAL nor partfeed's sources;
# - each shared library's dynamic symbols are partfeed's public API only
#   (partfeed::..., its typeinfo and vtables, the C interface partfeed_...);
# - both kinds of library, the CMake package and the pkg-config file are there.

file(GLOB headers "${PREFIX}/include/partfeed/*.h")
if(NOT headers)
  message(FATAL_ERROR "no headers in ${PREFIX}/include/partfeed")
endif()
foreach(header IN LISTS headers)
  file(STRINGS "${header}" includes REGEX "^#include")
  foreach(line IN LISTS includes)
    if(line MATCHES "CGAL|\"(core|fence|trap|io|c_api)/")
      message(FATAL_ERROR "${header} includes what a consumer does not have: ${line}")
    endif()
  endforeach()
endforeach()

foreach(file cmake/partfeed/partfeedConfig.cmake cmake/partfeed/partfeedConfigVersion.cmake pkgconfig/partfeed.pc)
  if(NOT EXISTS "${PREFIX}/${LIBDIR}/${file}")
    message(FATAL_ERROR "missing ${LIBDIR}/${file}")
  endif()
endforeach()

file(GLOB shared_libraries "${PREFIX}/${LIBDIR}/libpartfeed_*.so")
file(GLOB static_libraries "${PREFIX}/${LIBDIR}/libpartfeed_*.a")
list(LENGTH shared_libraries shared_count)
list(LENGTH static_libraries static_count)
if(shared_count EQUAL 0 OR NOT shared_count EQUAL static_count)
  message(FATAL_ERROR "expected each library shared and static, found ${shared_count} .so and ${static_count} .a")
endif()

foreach(library IN LISTS shared_libraries)
  execute_process(COMMAND nm -D --defined-only -C "${library}" OUTPUT_VARIABLE symbols RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "nm failed on ${library}")
  endif()
  string(REPLACE "\n" ";" lines "${symbols}")
  set(exported 0)
  foreach(line IN LISTS lines)
    # "ADDRESS TYPE NAME"; absolute symbols (A) are the version nodes.
    if(NOT line MATCHES "^[0-9a-f]+ ([A-Za-z]) (.*)$" OR CMAKE_MATCH_1 STREQUAL "A")
      continue()
    endif()
    set(name "${CMAKE_MATCH_2}")
    if(NOT name MATCHES "^(partfeed::|partfeed_|typeinfo for partfeed::|typeinfo name for partfeed::|vtable for partfeed::)")
      message(FATAL_ERROR "${library} exports a symbol outside the public API: ${name}")
    endif()
    if(name MATCHES "::(anonymous namespace)::|::detail::|::Impl::")
      message(FATAL_ERROR "${library} exports an internal symbol: ${name}")
    endif()
    math(EXPR exported "${exported} + 1")
  endforeach()
  if(exported EQUAL 0)
    message(FATAL_ERROR "${library} exports nothing")
  endif()
  message(STATUS "${library}: ${exported} public symbols")
endforeach()
