# Driver of install.add_subdirectory_consumer (cmake -P): configures subdirectory_consumer/, a
# project that adds this source tree with add_subdirectory, on a view of the machine without
# GoogleTest and nanoflann (find_package of either fails), builds its C++ and Fortran programs
# against bgrid::bgrid and bgrid::fortran, and runs them. First it checks that the view does hide
# GoogleTest: the same configuration with BGRID_BUILD_TESTS=ON must stop for it.
#
# -DSOURCE_DIR=<bgrid source tree> -DWORK=<scratch folder> -DCXX=<C++ compiler>
# -DFortran=<Fortran compiler> [-DLAUNCHER=<compiler launcher, e.g. ccache>]
foreach(var SOURCE_DIR WORK CXX Fortran)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "subdirectory_consumer.cmake: -D${var}=... is required")
  endif()
endforeach()

include(${CMAKE_CURRENT_LIST_DIR}/../cmake/run_command.cmake)

file(REMOVE_RECURSE ${WORK} ${WORK}-tests-on)
set(configure
  ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/subdirectory_consumer --no-warn-unused-cli
  -DBGRID_SOURCE_DIR=${SOURCE_DIR} -DCMAKE_BUILD_TYPE=Release
  -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_Fortran_COMPILER=${Fortran}
  -DCMAKE_DISABLE_FIND_PACKAGE_GTest=TRUE -DCMAKE_DISABLE_FIND_PACKAGE_nanoflann=TRUE)
if(LAUNCHER)
  list(APPEND configure
    -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER} -DCMAKE_Fortran_COMPILER_LAUNCHER=${LAUNCHER})
endif()

# The view hides GoogleTest: asking for the tests must stop configuration, naming the package.
execute_process(COMMAND ${configure} -B ${WORK}-tests-on -DBGRID_BUILD_TESTS=ON
  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(status EQUAL 0 OR NOT output MATCHES "libgtest-dev")
  message(FATAL_ERROR "with BGRID_BUILD_TESTS=ON and GoogleTest hidden, configuration did not "
                      "stop for GoogleTest (status ${status}):\n${output}")
endif()
file(REMOVE_RECURSE ${WORK}-tests-on)

run("configuring the consumer" COMMAND ${configure} -B ${WORK})
run("building the consumer" COMMAND ${CMAKE_COMMAND} --build ${WORK} -j2
  --target subdirectory_consumer_cxx subdirectory_consumer_fortran)
run("the C++ consumer" COMMAND ${WORK}/subdirectory_consumer_cxx)
run("the Fortran consumer" COMMAND ${WORK}/subdirectory_consumer_fortran)
