# Runs one legacy_sph program in a fresh folder and checks what it did. Called by the tests of
# tests/legacy/CMakeLists.txt as  cmake -DPROGRAM=... [options] -P run_case.cmake
#
#   PROGRAM          the program to run
#   WORKDIR          its working folder, emptied first
#   INPUT            lines for standard input (a CMake list), e.g. "40;0"
#   NAMELIST         lines of a namelist file run.nml written into WORKDIR and passed as the
#                    program's argument (a CMake list; "@WORKDIR@" stands for WORKDIR)
#   ARGS             arguments instead of run.nml
#   EXPECT_FAIL      ON: the run must end with a non-zero exit status (default: status 0)
#   EXPECT_REGEX     regular expressions the output (stdout and stderr) must match
#   REJECT_REGEX     regular expressions it must not match
#   SAME_AS          a folder whose files FILES must equal those the run wrote, byte for byte
#   DIFFER_FROM      a folder; at least one of FILES must differ from it
#   CLOSE_TO         a folder whose FILES the run's must match within RTOL, ATOL (compare_dat)
#   FILES            file names, in OUTDIR
#   OUTDIR           where the run writes (default WORKDIR/data)
#   CHECK            a program (and its arguments, a CMake list) run afterwards in WORKDIR,
#                    which must exit with status 0
#   COMPARE_DAT      the compare_dat program, for CLOSE_TO
#   LINES_REGEX      pairs "file|regex": the file (in OUTDIR) must hold a line matching regex
#   SAME_SCREEN_AS   a folder of an earlier run: the screen output (output.txt, which every run
#                    writes into WORKDIR) must be the same line for line, except the lines that
#                    hold the clock (Date, Time, Elapsed CPU time, the "time:" table)
cmake_minimum_required(VERSION 3.25)

# CASE names a file (written by tests/legacy/CMakeLists.txt) that sets the options above.
if(CASE)
  include(${CASE})
endif()

function(fail what)
  message(FATAL_ERROR "${what}\n---- output of ${PROGRAM} ----\n${output}")
endfunction()

if(NOT PROGRAM OR NOT WORKDIR)
  message(FATAL_ERROR "run_case.cmake needs PROGRAM and WORKDIR")
endif()
file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR})
if(NOT OUTDIR)
  set(OUTDIR ${WORKDIR}/data)
endif()

set(stdin_file ${WORKDIR}/stdin.txt)
set(text "")
foreach(line IN LISTS INPUT)
  string(APPEND text "${line}\n")
endforeach()
file(WRITE ${stdin_file} "${text}")

set(args ${ARGS})
if(DEFINED NAMELIST)
  set(text "")
  foreach(line IN LISTS NAMELIST)
    string(REPLACE "@WORKDIR@" "${WORKDIR}" line "${line}")
    string(APPEND text "${line}\n")
  endforeach()
  file(WRITE ${WORKDIR}/run.nml "${text}")
  list(APPEND args run.nml)
endif()

execute_process(COMMAND ${PROGRAM} ${args}
  WORKING_DIRECTORY ${WORKDIR}
  INPUT_FILE ${stdin_file}
  OUTPUT_VARIABLE output ERROR_VARIABLE output
  RESULT_VARIABLE status)
file(WRITE ${WORKDIR}/output.txt "${output}")

if(EXPECT_FAIL)
  if(status EQUAL 0)
    fail("${PROGRAM} exited with status 0, a failure was expected")
  endif()
  if(NOT status MATCHES "^[0-9]+$")
    fail("${PROGRAM} did not exit normally: ${status}")
  endif()
elseif(NOT status EQUAL 0)
  fail("${PROGRAM} exited with status ${status}")
endif()

foreach(re IN LISTS EXPECT_REGEX)
  if(NOT output MATCHES "${re}")
    fail("the output does not match '${re}'")
  endif()
endforeach()
foreach(re IN LISTS REJECT_REGEX)
  if(re STREQUAL "")
    continue()
  endif()
  if(output MATCHES "${re}")
    fail("the output matches '${re}'")
  endif()
endforeach()

foreach(entry IN LISTS LINES_REGEX)
  if(NOT entry MATCHES "^([^|]+)\\|(.*)$")
    message(FATAL_ERROR "LINES_REGEX entry '${entry}' is not file|regex")
  endif()
  set(f ${CMAKE_MATCH_1})
  set(re ${CMAKE_MATCH_2})
  if(NOT EXISTS ${OUTDIR}/${f})
    fail("the run wrote no ${f}")
  endif()
  file(STRINGS ${OUTDIR}/${f} hits REGEX "${re}")
  if(NOT hits)
    fail("${f} has no line matching '${re}'")
  endif()
endforeach()

foreach(f IN LISTS FILES)
  if(NOT EXISTS ${OUTDIR}/${f})
    fail("the run wrote no ${f}")
  endif()
endforeach()

if(SAME_AS)
  foreach(f IN LISTS FILES)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${SAME_AS}/${f} ${OUTDIR}/${f}
      RESULT_VARIABLE differ)
    if(differ)
      fail("${OUTDIR}/${f} differs from ${SAME_AS}/${f}")
    endif()
  endforeach()
endif()

if(DIFFER_FROM)
  set(any_differs FALSE)
  foreach(f IN LISTS FILES)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${DIFFER_FROM}/${f} ${OUTDIR}/${f}
      RESULT_VARIABLE differ)
    if(differ)
      set(any_differs TRUE)
    endif()
  endforeach()
  if(NOT any_differs)
    fail("the files ${FILES} equal those of ${DIFFER_FROM}: the change had no effect")
  endif()
endif()

if(CLOSE_TO)
  foreach(f IN LISTS FILES)
    execute_process(COMMAND ${COMPARE_DAT} ${CLOSE_TO}/${f} ${OUTDIR}/${f} ${RTOL} ${ATOL}
      OUTPUT_VARIABLE cmp ERROR_VARIABLE cmp RESULT_VARIABLE differ)
    message(STATUS "${f}: ${cmp}")
    if(differ)
      fail("${OUTDIR}/${f} is not within ${RTOL}, ${ATOL} of ${CLOSE_TO}/${f}: ${cmp}")
    endif()
  endforeach()
endif()

# screen_lines(<file> <var>): the lines of a screen output without those that hold the clock.
function(screen_lines file var)
  file(STRINGS ${file} lines)
  list(FILTER lines EXCLUDE REGEX "^ *(Date = |Time = |Elapsed CPU time = |time: )")
  set(${var} "${lines}" PARENT_SCOPE)
endfunction()
if(SAME_SCREEN_AS)
  screen_lines(${SAME_SCREEN_AS}/output.txt expected)
  screen_lines(${WORKDIR}/output.txt got)
  list(LENGTH expected n_expected)
  list(LENGTH got n_got)
  if(NOT n_got EQUAL n_expected)
    fail("the screen output has ${n_got} lines (without the clock), ${SAME_SCREEN_AS}'s ${n_expected}")
  endif()
  math(EXPR last "${n_got} - 1")
  foreach(k RANGE ${last})
    list(GET expected ${k} a)
    list(GET got ${k} b)
    if(NOT a STREQUAL b)
      fail("screen line ${k} differs from ${SAME_SCREEN_AS}'s:\n  ${a}\n  ${b}")
    endif()
  endforeach()
  message(STATUS "screen output: ${n_got} lines (without the clock) as in ${SAME_SCREEN_AS}")
endif()

if(CHECK)
  execute_process(COMMAND ${CHECK} WORKING_DIRECTORY ${WORKDIR}
    OUTPUT_VARIABLE check_out ERROR_VARIABLE check_out RESULT_VARIABLE check_status)
  message(STATUS "${check_out}")
  if(NOT check_status EQUAL 0)
    fail("the check ${CHECK} failed (${check_status}):\n${check_out}")
  endif()
endif()
