# Runs a command-line tool and a print mode of test_c_api on one part and
# requires the same standard output, byte for byte, and the same exit status:
# the proof that the C interface gives the same JSON as the tools.
#
#   cmake -DCLI=TOOL -DCLI_ARGS="--flag|value" -DPROGRAM=test_c_api -DMODE=print_fence_json
#         -DPART=FILE [-DOPTIONS=JSON] -P compare_with_cli.cmake
#
# CLI_ARGS separates arguments with "|": a ";" would not survive add_test.
string(REPLACE "|" ";" cli_args "${CLI_ARGS}")
execute_process(COMMAND "${CLI}" "${PART}" --format json ${cli_args}
  OUTPUT_VARIABLE cli_output ERROR_VARIABLE cli_errors RESULT_VARIABLE cli_status)
if(DEFINED OPTIONS)
  execute_process(COMMAND "${PROGRAM}" "${MODE}" "${PART}" "${OPTIONS}"
    OUTPUT_VARIABLE c_output ERROR_VARIABLE c_errors RESULT_VARIABLE c_status)
else()
  execute_process(COMMAND "${PROGRAM}" "${MODE}" "${PART}"
    OUTPUT_VARIABLE c_output ERROR_VARIABLE c_errors RESULT_VARIABLE c_status)
endif()
if(cli_output STREQUAL "")
  message(FATAL_ERROR "the tool printed nothing (status ${cli_status}): ${cli_errors}")
endif()
if(NOT cli_status STREQUAL c_status)
  message(FATAL_ERROR "exit status: tool ${cli_status}, C interface ${c_status}\n${cli_errors}\n${c_errors}")
endif()
if(NOT cli_output STREQUAL c_output)
  message(FATAL_ERROR "outputs differ\ntool:        ${cli_output}\nC interface: ${c_output}")
endif()
message(STATUS "same output (status ${c_status}): ${c_output}")
