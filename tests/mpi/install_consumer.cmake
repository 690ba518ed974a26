# mpi.install_consumer: installs the build tree into a fresh prefix, then builds a C program on
# bgrid_mpi there twice, with CMake (find_package(bgrid), bgrid::mpi) and with the C compiler and
# pkg-config bgrid-mpi, and runs each on 2 ranks.
# Arguments: BUILD_DIR, SOURCE_DIR, WORK, CC, MPIEXEC.
foreach(var BUILD_DIR SOURCE_DIR WORK CC MPIEXEC)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_consumer.cmake needs -D${var}=...")
  endif()
endforeach()

include(${CMAKE_CURRENT_LIST_DIR}/../cmake/run_command.cmake)

file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
run("install" COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# With CMake.
run("configure the CMake consumer" COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/mpi/consumer -B ${WORK}/cmake
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_C_COMPILER=${CC})
run("build the CMake consumer" COMMAND ${CMAKE_COMMAND} --build ${WORK}/cmake)
run("the CMake consumer on 2 ranks" COMMAND ${MPIEXEC} --oversubscribe -n 2 ${WORK}/cmake/consumer)

# With pkg-config: the flags of bgrid-mpi (with the MPI's own), an rpath to its libdir.
set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig)
execute_process(COMMAND pkg-config --cflags --libs bgrid-mpi RESULT_VARIABLE rc
  OUTPUT_VARIABLE flags OUTPUT_STRIP_TRAILING_WHITESPACE)
execute_process(COMMAND pkg-config --variable=libdir bgrid-mpi
  OUTPUT_VARIABLE libdir OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pkg-config bgrid-mpi failed")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
run("build the pkg-config consumer" COMMAND ${CC} -Wall -Wextra -o ${WORK}/consumer_pc ${SOURCE_DIR}/tests/mpi/consumer/consumer.c
    ${flags} -Wl,-rpath,${libdir})
run("the pkg-config consumer on 2 ranks" COMMAND ${MPIEXEC} --oversubscribe -n 2 ${WORK}/consumer_pc)
