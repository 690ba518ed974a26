# Configures SOURCE_DIR into BUILD_DIR with FLANG as the Fortran compiler (C++ stays CXX) and
# builds TARGETS (comma-separated): the second compiler's tree of the flang.* tests.
#   cmake -DSOURCE_DIR=... -DBUILD_DIR=... -DFLANG=... -DCXX=... [-DCXX_LAUNCHER=...]
#         -DTARGETS=a,b -DGENERATOR=... -P flang_build.cmake
cmake_minimum_required(VERSION 3.25)

include(${CMAKE_CURRENT_LIST_DIR}/../cmake/run_command.cmake)

# Debian's flang-new 16 links executables against its runtime (libFortranRuntime.a,
# libFortranDecimal.a, libFortran_main.a) without telling the linker where that is: the
# libraries live in the LLVM folder beside the real driver (/usr/bin/flang-new-16 is a link to
# it), not on the linker's path. The folder is found from the driver, so that any install works.
get_filename_component(driver ${FLANG} REALPATH)
get_filename_component(runtime_dir ${driver} DIRECTORY)
get_filename_component(runtime_dir ${runtime_dir}/../lib ABSOLUTE)
set(link_flags "")
if(EXISTS ${runtime_dir}/libFortranRuntime.a)
  set(link_flags -L${runtime_dir})
endif()

set(launcher "")
if(CXX_LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_LAUNCHER})
endif()

string(REPLACE "," ";" targets "${TARGETS}")
cmake_host_system_information(RESULT cores QUERY NUMBER_OF_LOGICAL_CORES)
run("configure with the Fortran compiler ${FLANG}" COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}
    -B ${BUILD_DIR} -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_Fortran_COMPILER=${FLANG} -DCMAKE_CXX_COMPILER=${CXX} ${launcher}
    "-DCMAKE_EXE_LINKER_FLAGS=${link_flags}" "-DCMAKE_SHARED_LINKER_FLAGS=${link_flags}"
    -DBGRID_BUILD_TESTS=OFF -DBGRID_BUILD_BENCHMARKS=OFF
    # Without bgrid_mpi, which this tree does not build: its install (flang.install_consumer)
    # would otherwise miss the library.
    -DBGRID_ENABLE_MPI=OFF)
# The tree must really be flang's: CMake's record of the compiler it identified.
file(GLOB compiler_file ${BUILD_DIR}/CMakeFiles/*/CMakeFortranCompiler.cmake)
include(${compiler_file})
if(NOT CMAKE_Fortran_COMPILER_ID STREQUAL "LLVMFlang")
  message(FATAL_ERROR "the second tree's Fortran compiler is ${CMAKE_Fortran_COMPILER_ID}, not flang")
endif()
message(STATUS "Fortran compiler of the second tree: ${CMAKE_Fortran_COMPILER_ID} "
               "${CMAKE_Fortran_COMPILER_VERSION} (${CMAKE_Fortran_COMPILER})")
run("build ${TARGETS}" COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --parallel ${cores}
    --target ${targets})
# Warnings are kept clean with the second compiler too (flang-new reports the options it ignores).
string(REGEX MATCHALL "[^\n]*warning:[^\n]*" warnings "${output}")
if(warnings)
  string(REPLACE ";" "\n" warnings "${warnings}")
  message(FATAL_ERROR "the flang build warns:\n${warnings}")
endif()
file(STRINGS ${BUILD_DIR}/CMakeCache.txt module REGEX "^BGRID_FORTRAN_MODULE:")
message(STATUS "built ${TARGETS}; ${module}")
