# Runs an example script into an empty folder and checks that it succeeded and
# wrote the files expected: cmake -DPYTHON=... -DSCRIPT=... -DPART=... -DOUT=...
# -DEXPECTED="a.svg;b.svg" -P run_example.cmake
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${PYTHON} ${SCRIPT} ${PART} --out ${OUT} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${SCRIPT} ${PART} --out ${OUT} failed: ${status}")
endif()
foreach(name IN LISTS EXPECTED)
  if(NOT EXISTS ${OUT}/${name})
    message(FATAL_ERROR "${SCRIPT} did not write ${OUT}/${name}")
  endif()
  file(READ ${OUT}/${name} head LIMIT 200)
  if(NOT head MATCHES "<svg")
    message(FATAL_ERROR "${OUT}/${name} is not an SVG document")
  endif()
endforeach()
