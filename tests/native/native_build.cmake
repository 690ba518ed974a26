# Configures SOURCE_DIR into BUILD_DIR with -DBGRID_NATIVE=ON, builds TARGETS (comma-separated)
# and runs their tests there.
#   cmake -DSOURCE_DIR=... -DBUILD_DIR=... -DTARGETS=a,b -DGENERATOR=... -DCTEST=... -P native_build.cmake
cmake_minimum_required(VERSION 3.25)

include(${CMAKE_CURRENT_LIST_DIR}/../cmake/run_command.cmake)

string(REPLACE "," ";" targets "${TARGETS}")
cmake_host_system_information(RESULT cores QUERY NUMBER_OF_LOGICAL_CORES)
run("configure with BGRID_NATIVE=ON" COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BUILD_DIR}
    -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release -DBGRID_NATIVE=ON -DBGRID_BUILD_BENCHMARKS=OFF)
run("build ${TARGETS}" COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --parallel ${cores} --target ${targets})
file(STRINGS ${BUILD_DIR}/cpp/CMakeFiles/bgrid_objects.dir/flags.make flags REGEX "^CXX_FLAGS")
if(NOT flags MATCHES "-march=native")
  message(FATAL_ERROR "the core was not compiled with -march=native: ${flags}")
endif()
run("the native suites" COMMAND ${CTEST} --test-dir ${BUILD_DIR} --output-on-failure
    --parallel ${cores}
    -R "^cpp\\.")
string(REGEX MATCH "[0-9]+% tests passed[^\n]*" summary "${output}")
message(STATUS "-march=native build: ${summary}")
