# Runs PROGRAM and passes only if it stops with a non-zero exit status and its output matches
# REGEX: an error stop, not a plain stop or a return.
#   cmake -DPROGRAM=... -DREGEX=... -P expect_error_stop.cmake
execute_process(COMMAND ${PROGRAM} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
message("${out}")
if(status EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} ended with exit status 0; an error stop was expected")
endif()
if(NOT out MATCHES "${REGEX}")
  message(FATAL_ERROR "the output of ${PROGRAM} lacks '${REGEX}'")
endif()
message(STATUS "exit status ${status}, message as expected")
