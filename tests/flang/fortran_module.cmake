# Module bgrid under flang. Where the flang tree built it (BGRID_FORTRAN_MODULE, decided by the
# compiler probe of fortran/CMakeLists.txt), a tree of its own with the tests on builds the Fortran
# module tests and runs them (fortran.test_*). Where it did not, the probe's verdict is checked
# against the module itself: bgrid.f90 must then fail to compile with flang, or the probe is
# wrong and the test fails.
#   cmake -DSOURCE_DIR=... -DFLANG_TREE=... -DBUILD_DIR=... -DFLANG=... -DCXX=... -DGENERATOR=...
#         -DCTEST=... -P fortran_module.cmake
cmake_minimum_required(VERSION 3.25)

include(${CMAKE_CURRENT_LIST_DIR}/../cmake/run_command.cmake)

file(STRINGS ${FLANG_TREE}/CMakeCache.txt module REGEX "^BGRID_FORTRAN_MODULE:")
file(STRINGS ${FLANG_TREE}/CMakeCache.txt link_flags REGEX "^CMAKE_EXE_LINKER_FLAGS:")
string(REGEX REPLACE "^[^=]*=" "" link_flags "${link_flags}")

if(NOT module)
  message(FATAL_ERROR "${FLANG_TREE}/CMakeCache.txt has no BGRID_FORTRAN_MODULE")
endif()
if(module MATCHES "=(FALSE|OFF|0)?$")
  file(REMOVE_RECURSE ${BUILD_DIR})
  file(MAKE_DIRECTORY ${BUILD_DIR})
  execute_process(COMMAND ${FLANG} -c ${SOURCE_DIR}/fortran/bgrid.f90 -I${SOURCE_DIR}/fortran
    -o bgrid.o WORKING_DIRECTORY ${BUILD_DIR}
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(status EQUAL 0)
    message(FATAL_ERROR "the flang tree has no module bgrid, but ${FLANG} compiles bgrid.f90: "
      "the probe of fortran/CMakeLists.txt is wrong")
  endif()
  string(REGEX MATCH "not yet implemented[^\n]*" reason "${out}")
  if(NOT reason)
    set(reason "${out}")
  endif()
  message(STATUS "module bgrid is not built with ${FLANG}, which says: ${reason}")
  return()
endif()

set(tests test_version test_module_vs_brute_force test_module_errors test_module_lifecycle
    test_module_error_stop)
string(REPLACE ";" "|" regex "${tests}")
cmake_host_system_information(RESULT cores QUERY NUMBER_OF_LOGICAL_CORES)
run("configure the module tree" COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BUILD_DIR} -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_Fortran_COMPILER=${FLANG} -DCMAKE_CXX_COMPILER=${CXX}
    "-DCMAKE_EXE_LINKER_FLAGS=${link_flags}" "-DCMAKE_SHARED_LINKER_FLAGS=${link_flags}"
    -DBGRID_BUILD_TESTS=ON -DBGRID_BUILD_BENCHMARKS=OFF)
run("build ${tests}" COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --parallel ${cores} --target ${tests})
run("the module tests" COMMAND ${CTEST} --test-dir ${BUILD_DIR} --output-on-failure
    -R "^fortran\\.(${regex})$")
string(REGEX MATCH "[0-9]+% tests passed[^\n]*" summary "${output}")
message(STATUS "module bgrid under flang: ${summary}")
