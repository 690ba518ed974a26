# mpi.install_fortran_consumer: installs the build tree into a fresh prefix, then builds a Fortran
# program on module bgrid_mpi there with CMake (find_package(bgrid), bgrid::fortran_mpi) and runs
# it on 2 ranks.
# Arguments: BUILD_DIR, SOURCE_DIR, WORK, FC, MPIEXEC.
foreach(var BUILD_DIR SOURCE_DIR WORK FC MPIEXEC)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_fortran_consumer.cmake needs -D${var}=...")
  endif()
endforeach()

include(${CMAKE_CURRENT_LIST_DIR}/../cmake/run_command.cmake)

file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
run("install" COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
run("configure the Fortran consumer" COMMAND ${CMAKE_COMMAND}
    -S ${SOURCE_DIR}/tests/mpi/fortran_consumer -B ${WORK}/cmake
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_Fortran_COMPILER=${FC})
run("build the Fortran consumer" COMMAND ${CMAKE_COMMAND} --build ${WORK}/cmake)
execute_process(COMMAND ${MPIEXEC} --oversubscribe -n 2 ${WORK}/cmake/consumer
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT out MATCHES "consumer ok")
  message(FATAL_ERROR "the Fortran consumer on 2 ranks failed (${rc}):\n${out}${err}")
endif()
message(STATUS "the Fortran consumer on 2 ranks: ${out}")
