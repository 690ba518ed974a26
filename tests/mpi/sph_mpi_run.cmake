# A run of the Liu & Liu program over MPI ranks against the one-process programs, file by file.
#
#   cmake -DMODE=reference -DWORK=<dir> -DPROGRAMS=<prog>,<prog>... [-DSTDIN=<a,b,...>]
#         [-DNML=<file>] -P sph_mpi_run.cmake
#     runs each one-process program in <dir>/ref_<n> (n = 1, 2, ...) and checks that they wrote
#     the same files, byte for byte (the book program with direct_find and with the drop-in).
#   cmake -DMODE=mpi -DWORK=<dir> -DPROGRAM=<prog> -DNP=<P> -DMPIEXEC=<mpiexec> -DREFS=<dir>,...
#         [-DEVERY=<k>] [-DSTDIN=...] [-DNML=<file>] -P sph_mpi_run.cmake
#     runs the MPI program on P ranks (SPH_MPI_PARTITION_EVERY=k when given) in <dir>/np<P>
#     and checks that every file it wrote is byte for byte the file of each reference folder,
#     and that it wrote the same set of files.
#
# With -DEXPECT_FAIL=1 every run must stop with one error line (' >>> ERROR <<< : ...'), the
# same in all. STDIN is the program's standard input, one element a line (the step count, the "run
# more?" answers); NML a namelist file given as the one argument.
cmake_minimum_required(VERSION 3.16)

# The lists come with commas, so that no argument of the test's command holds a semicolon.
foreach(var STDIN PROGRAMS REFS)
  string(REPLACE "," ";" ${var} "${${var}}")
  list(REMOVE_ITEM ${var} "")
endforeach()

function(run_in dir label)
  file(REMOVE_RECURSE ${dir})
  file(MAKE_DIRECTORY ${dir})
  set(input ${dir}/stdin.txt)
  string(REPLACE ";" "\n" text "${STDIN}")
  file(WRITE ${input} "${text}\n")
  set(args "")
  if(NML)
    list(APPEND args ${NML})
  endif()
  execute_process(COMMAND ${ARGN} ${args}
    WORKING_DIRECTORY ${dir}
    INPUT_FILE ${input}
    OUTPUT_FILE ${dir}/stdout.txt
    ERROR_VARIABLE err
    RESULT_VARIABLE rc)
  if(EXPECT_FAIL)
    # The run must stop with the program's one error line, which is kept for the comparison
    # (mpiexec adds lines of its own about the failed process).
    string(FIND "${err}" ">>> ERROR <<<" first)
    string(FIND "${err}" ">>> ERROR <<<" last REVERSE)
    if(rc EQUAL 0 OR first EQUAL -1)
      message(FATAL_ERROR "${label}: '${ARGN} ${args}' in ${dir} did not stop with an error "
                          "(${rc}):\n${err}")
    endif()
    if(NOT first EQUAL last)
      message(FATAL_ERROR "${label}: more than one error line:\n${err}")
    endif()
    # The line of the error (its message may hold semicolons, so it is no CMake list).
    string(SUBSTRING "${err}" ${first} -1 lines)
    string(FIND "${lines}" "\n" end)
    if(NOT end EQUAL -1)
      string(SUBSTRING "${lines}" 0 ${end} lines)
    endif()
    file(WRITE ${dir}/error.txt "${lines}\n")
    message(STATUS "${label}: stopped with: ${lines}")
  elseif(NOT rc EQUAL 0)
    message(FATAL_ERROR "${label}: '${ARGN} ${args}' in ${dir} failed (${rc}):\n${err}")
  endif()
  file(GLOB files RELATIVE ${dir}/data ${dir}/data/*)
  if(NOT files)
    message(FATAL_ERROR "${label}: wrote no file in ${dir}/data")
  endif()
endfunction()

# Every file of a/data is in b/data with the same bytes, and no other.
function(same_files a b label)
  file(GLOB fa RELATIVE ${a}/data ${a}/data/*)
  file(GLOB fb RELATIVE ${b}/data ${b}/data/*)
  list(SORT fa)
  list(SORT fb)
  if(NOT fa STREQUAL fb)
    message(FATAL_ERROR "${label}: ${a}/data holds (${fa}), ${b}/data holds (${fb})")
  endif()
  foreach(f IN LISTS fa)
    execute_process(COMMAND cmp ${a}/data/${f} ${b}/data/${f}
      OUTPUT_VARIABLE out ERROR_VARIABLE out RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${label}: ${f} differs: ${out}")
    endif()
  endforeach()
  if(EXPECT_FAIL)
    execute_process(COMMAND cmp ${a}/error.txt ${b}/error.txt
      OUTPUT_VARIABLE out ERROR_VARIABLE out RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      file(READ ${a}/error.txt ea)
      file(READ ${b}/error.txt eb)
      message(FATAL_ERROR "${label}: the error differs:\n${ea}${eb}")
    endif()
  endif()
  list(LENGTH fa n)
  message(STATUS "${label}: ${n} files byte-identical to ${b}/data (${fa})")
endfunction()

if(MODE STREQUAL "reference")
  set(k 0)
  foreach(prog IN LISTS PROGRAMS)
    math(EXPR k "${k} + 1")
    run_in(${WORK}/ref_${k} "reference ${prog}" ${prog})
    if(k GREATER 1)
      same_files(${WORK}/ref_${k} ${WORK}/ref_1 "reference ${prog}")
    endif()
  endforeach()
elseif(MODE STREQUAL "mpi")
  set(env "")
  set(every "10 (the default)")
  if(EVERY)
    set(env ${CMAKE_COMMAND} -E env SPH_MPI_PARTITION_EVERY=${EVERY})
    set(every ${EVERY})
  endif()
  string(TIMESTAMP t0 "%s")
  run_in(${WORK}/np${NP} "${NP} ranks" ${env} ${MPIEXEC} -n ${NP} --oversubscribe ${PROGRAM})
  string(TIMESTAMP t1 "%s")
  math(EXPR seconds "${t1} - ${t0}")
  message(STATUS "${NP} ranks (partition every ${every} steps): ${seconds} s")
  foreach(ref IN LISTS REFS)
    same_files(${WORK}/np${NP} ${ref} "${NP} ranks")
  endforeach()
else()
  message(FATAL_ERROR "MODE must be reference or mpi")
endif()
