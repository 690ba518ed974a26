# Configures SOURCE_DIR into BUILD_DIR with -DBGRID_SANITIZE=SANITIZE and builds TARGETS
# (comma-separated), then checks that the core and the Fortran code were compiled with the
# sanitizers, so that a tree built without them cannot pass for a sanitized one.
#   cmake -DSOURCE_DIR=... -DBUILD_DIR=... -DSANITIZE=address,undefined -DTARGETS=a,b
#         -DGENERATOR=... -DCXX=... -DFORTRAN=... [-DLAUNCHER=ccache] -P sanitize_build.cmake
cmake_minimum_required(VERSION 3.25)

include(${CMAKE_CURRENT_LIST_DIR}/../cmake/run_command.cmake)

string(REPLACE "," ";" targets "${TARGETS}")
set(launcher "")
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER} -DCMAKE_Fortran_COMPILER_LAUNCHER=${LAUNCHER})
endif()
cmake_host_system_information(RESULT cores QUERY NUMBER_OF_LOGICAL_CORES)
# RelWithDebInfo: optimised (the legacy code and the Fortran reference kernel need -O1 and up to
# round as the golden files do), with line numbers in the reports. The C++ at -O1: with the
# sanitizers' instrumentation, the search's many flattened instantiations take about half as
# long to compile as at -O2 (run_search.cpp 264 s against 448 s), and -O1 rounds as -O2 does
# (no contraction, no reassociation).
run("configure with BGRID_SANITIZE=${SANITIZE}" COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BUILD_DIR}
    -G ${GENERATOR} -DCMAKE_BUILD_TYPE=RelWithDebInfo
    # Line tables only (-g1): the sanitizers' reports keep their file and line, and the search's
    # instantiations compile faster than with full debug information.
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DCMAKE_CXX_COMPILER=${CXX}
    -DCMAKE_Fortran_COMPILER=${FORTRAN} ${launcher} -DBGRID_SANITIZE=${SANITIZE}
    -DBGRID_BUILD_BENCHMARKS=OFF)
run("build ${TARGETS}" COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --parallel ${cores} --target ${targets})

string(REPLACE "," ";" sanitizers "${SANITIZE}")
list(GET sanitizers 0 first)
foreach(flags_file cpp/CMakeFiles/bgrid_objects.dir/flags.make
                   fortran/CMakeFiles/bgrid_fortran_objects.dir/flags.make)
  file(STRINGS ${BUILD_DIR}/${flags_file} flags REGEX "^(CXX|Fortran)_FLAGS")
  if(NOT flags MATCHES "-fsanitize=[^ ]*${first}")
    message(FATAL_ERROR "${flags_file}: not compiled with -fsanitize=${SANITIZE}: ${flags}")
  endif()
endforeach()
message(STATUS "built with -fsanitize=${SANITIZE}: ${TARGETS}")
