# partfeed_add_module(NAME SOURCES ... [MODULES m ...] [COMPILE_WITH t ...] [LINK_WITH t ...])
#
# One library module, compiled once and linked twice:
#   partfeed_NAME         static library (libpartfeed_NAME.a), exported as
#                         partfeed::NAME_static; what the tools, tests,
#                         benchmarks and the Python module link, since they
#                         also reach the internals in src/;
#   partfeed_NAME_shared  shared library (libpartfeed_NAME.so), exported as
#                         partfeed::NAME (the in-tree alias partfeed::NAME is
#                         the same target, as for a consumer).
# Objects are position independent (so the static library can go into a
# plugin or a Python extension) and have hidden visibility: the shared
# library's symbol table holds what the public headers mark PARTFEED_API.
#
# MODULES: other partfeed modules this one's public API builds on.
# COMPILE_WITH: header-only dependencies of the sources (CGAL, nlohmann_json);
#   they stay out of the libraries' link interfaces, so a consumer needs
#   none of them.
# LINK_WITH: run-time libraries the objects call (beyond gmpxx, which the
#   public headers expose and every module links publicly).
function(partfeed_add_module name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;MODULES;COMPILE_WITH;LINK_WITH")
  set(objects partfeed_${name}_objects)
  set(static partfeed_${name})
  set(shared partfeed_${name}_shared)

  add_library(${objects} OBJECT ${arg_SOURCES})
  set_target_properties(${objects} PROPERTIES
    POSITION_INDEPENDENT_CODE ON
    C_VISIBILITY_PRESET hidden
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  target_include_directories(${objects} PRIVATE
    ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${objects} PRIVATE PkgConfig::GMPXX ${arg_COMPILE_WITH} partfeed_warnings)
  if(arg_COMPILE_WITH MATCHES "CGAL")
    target_compile_definitions(${objects} PRIVATE CGAL_LICENSE_ERROR)
    # GCC 12 reports -Wmaybe-uninitialized inside CGAL 5.5's Epic_converter
    # (std::pair of an optional-like direction) once it is inlined into the
    # kernel's filtered predicates at -O2; the warning is a false positive in
    # CGAL's header, not in partfeed, so it is silenced for these targets only.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${objects} PRIVATE -Wno-maybe-uninitialized)
    endif()
  endif()

  set(static_modules)
  set(shared_modules)
  foreach(module IN LISTS arg_MODULES)
    list(APPEND static_modules partfeed_${module})
    list(APPEND shared_modules partfeed_${module}_shared)
  endforeach()

  add_library(${static} STATIC $<TARGET_OBJECTS:${objects}>)
  add_library(${shared} SHARED $<TARGET_OBJECTS:${objects}>)
  add_library(partfeed::${name} ALIAS ${shared})
  add_library(partfeed::${name}_static ALIAS ${static})
  set_target_properties(${static} PROPERTIES EXPORT_NAME ${name}_static OUTPUT_NAME partfeed_${name})
  # INSTALL_RPATH: an installed module finds the modules it needs beside
  # it, so a host can load it by path (ctypes, dlopen) without
  # LD_LIBRARY_PATH.
  set_target_properties(${shared} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME partfeed_${name}
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
    INSTALL_RPATH "$ORIGIN")
  foreach(library ${static} ${shared})
    target_include_directories(${library} PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
      $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${library} PUBLIC PkgConfig::GMPXX PRIVATE ${arg_LINK_WITH})
  endforeach()
  # Every symbol a shared module uses must be defined in it or exported by
  # the modules it links, so a missing PARTFEED_API fails here, at link time,
  # not in a consumer. (Sanitizer runtimes are linked into executables only.)
  if(NOT PARTFEED_SANITIZE AND NOT PARTFEED_FUZZ)
    target_link_options(${shared} PRIVATE -Wl,--no-undefined)
  endif()
  target_link_options(${shared} PRIVATE -Wl,--version-script=${PROJECT_SOURCE_DIR}/cmake/partfeed_exports.map)
  set_property(TARGET ${shared} APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/partfeed_exports.map)
  target_link_libraries(${static} PUBLIC ${static_modules})
  target_link_libraries(${shared} PUBLIC ${shared_modules})

  if(PARTFEED_INSTALL)
    install(TARGETS ${static} ${shared} EXPORT partfeedTargets
      ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
      LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_COMPONENT Development
      RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endfunction()
