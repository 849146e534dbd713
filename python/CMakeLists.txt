# The Python module: the extension _partfeed (pybind11) and the pure-Python
# package partfeed around it, assembled in ${CMAKE_BINARY_DIR}/python/partfeed
# so that PYTHONPATH=<build>/python imports it from the build tree.
# Debian's python3-dev, pybind11-dev and python3-pytest (scripts/setup.sh)
# are for the system interpreter, which need not be the first python3 on
# PATH (pyenv, a virtual environment): prefer it unless one is named.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 QUIET COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "partfeed: Python module not built (needs Python 3 with its development files, and pybind11;"
                 " on Debian: python3-dev pybind11-dev)")
  return()
endif()
message(STATUS "partfeed: Python module for Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION}")

set(PARTFEED_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/partfeed)
set(PARTFEED_PYTHON_SOURCES
  partfeed/__init__.py
  partfeed/errors.py
  partfeed/part.py
  partfeed/fences.py
  partfeed/traps.py
  partfeed/_exact.py
  partfeed/_options.py
  partfeed/_record.py
  partfeed/_report.py
  partfeed/_atomic_file.py
)

# NO_EXTRAS: no link-time optimisation (the partfeed libraries are not built
# for it, so it gains little, and GCC warns about its serial LTRANS jobs).
pybind11_add_module(_partfeed NO_EXTRAS partfeed_module.cpp part_state.cpp exception_translation.cpp)
# The static libraries (position independent): the extension is then one
# self-contained file, wherever the package is installed.
target_link_libraries(_partfeed PRIVATE partfeed::partfeed_static $<BUILD_INTERFACE:partfeed_warnings>)
set_target_properties(_partfeed PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PARTFEED_PYTHON_PACKAGE_DIR})

# The .py files are copied, not linked, so the build tree's package is
# complete on its own; they are copied again whenever one changes.
set(copied_sources)
foreach(source IN LISTS PARTFEED_PYTHON_SOURCES)
  get_filename_component(file_name ${source} NAME)
  add_custom_command(OUTPUT ${PARTFEED_PYTHON_PACKAGE_DIR}/${file_name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/${source} ${PARTFEED_PYTHON_PACKAGE_DIR}/${file_name}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source}
    COMMENT "Copying ${source} into the build tree's Python package")
  list(APPEND copied_sources ${PARTFEED_PYTHON_PACKAGE_DIR}/${file_name})
endforeach()
add_custom_target(partfeed_python_sources ALL DEPENDS ${copied_sources})
add_dependencies(_partfeed partfeed_python_sources)

if(PARTFEED_INSTALL)
  # Empty: where Debian's python3 looks for packages under the install prefix,
  # lib/python3/dist-packages for /usr (Debian's own packages) and
  # lib/python3.X/dist-packages for any other prefix (as for /usr/local).
  # Not ${CMAKE_INSTALL_LIBDIR}: under /usr that is the multiarch
  # lib/x86_64-linux-gnu, where Python does not look. Other Pythons (a virtual
  # environment, another distribution) name their directory here, e.g. their
  # sysconfig "platlib".
  set(PARTFEED_PYTHON_INSTALL_DIR "" CACHE STRING
      "Where to install the Python package partfeed, relative to CMAKE_INSTALL_PREFIX or absolute (empty: Debian's dist-packages for the prefix)")
  set(python_install_dir ${PARTFEED_PYTHON_INSTALL_DIR})
  if(NOT python_install_dir)
    if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
      set(python_install_dir lib/python3/dist-packages)
    else()
      set(python_install_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
    endif()
  endif()
  install(TARGETS _partfeed LIBRARY DESTINATION ${python_install_dir}/partfeed COMPONENT python)
  install(FILES ${PARTFEED_PYTHON_SOURCES} DESTINATION ${python_install_dir}/partfeed COMPONENT python)
endif()

if(PARTFEED_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/python ${CMAKE_BINARY_DIR}/tests/python)
endif()
