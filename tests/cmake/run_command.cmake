# run(<what> [DIR <dir>] [INPUT <file>] COMMAND <command> [<arg>...])
#
# For the test scripts that drive whole builds and programs (cmake -P): runs the command, in <dir>
# and with <file> as its standard input when given, and stops the script with <what>, the command
# and its output when it fails. The output (stdout and stderr together) is left in ${output}.
function(run what)
  cmake_parse_arguments(PARSE_ARGV 1 a "" "DIR;INPUT" "COMMAND")
  if(NOT a_COMMAND)
    message(FATAL_ERROR "run(${what}): no COMMAND")
  endif()
  set(extra "")
  if(a_DIR)
    list(APPEND extra WORKING_DIRECTORY ${a_DIR})
  endif()
  if(a_INPUT)
    list(APPEND extra INPUT_FILE ${a_INPUT})
  endif()
  execute_process(COMMAND ${a_COMMAND} ${extra} RESULT_VARIABLE status
                  OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${a_COMMAND}\n${out}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()
