# mpi.<mode>.np<P>: bgrid_mpi on P = 1..4 ranks (oversubscribed on small machines), each rank
# checked against the one-process finder on the whole set.
if(NOT BGRID_ENABLE_MPI)
  return()
endif()
add_executable(bgrid_mpi_test mpi_test.cpp)
target_link_libraries(bgrid_mpi_test PRIVATE bgrid_mpi bgrid_warnings bgrid_exact_fp bgrid_native)
target_compile_definitions(bgrid_mpi_test PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)

# CI runs as root, which Open MPI refuses unless told otherwise; set for these tests only. Single
# copy through CMA is off because containers often forbid ptrace between processes.
set(bgrid_mpi_test_environment
  OMPI_ALLOW_RUN_AS_ROOT=1
  OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  OMPI_MCA_rmaps_base_oversubscribe=1
  OMPI_MCA_btl_vader_single_copy_mechanism=none)
foreach(mode pairs migrate ghosts gather errors)
  foreach(np 1 2 3 4)
    add_test(NAME mpi.${mode}.np${np}
      COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
              ${MPIEXEC_PREFLAGS} $<TARGET_FILE:bgrid_mpi_test> ${MPIEXEC_POSTFLAGS} ${mode})
    set_tests_properties(mpi.${mode}.np${np} PROPERTIES
      TIMEOUT 120
      PROCESSORS ${np}
      ENVIRONMENT "${bgrid_mpi_test_environment}")
  endforeach()
endforeach()

# The install used from outside, in C: CMake's bgrid::mpi and pkg-config's bgrid-mpi.
add_test(NAME mpi.install_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_consumer -DCC=${CMAKE_C_COMPILER}
          -DMPIEXEC=${MPIEXEC_EXECUTABLE} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)
set_tests_properties(mpi.install_consumer PROPERTIES
  TIMEOUT 300
  RESOURCE_LOCK install
  ENVIRONMENT "${bgrid_mpi_test_environment}")

# Module bgrid_mpi (fortran/mpi/) on P = 1..4 ranks against the serial module bgrid on the whole
# set (mpi.fortran_pairs), and its errors, agreed on every rank (mpi.fortran_errors).
if(TARGET bgrid_fortran_mpi)
  add_executable(bgrid_mpi_fortran_test fortran_test.f90)
  target_link_libraries(bgrid_mpi_fortran_test PRIVATE bgrid_fortran_mpi MPI::MPI_Fortran
    bgrid_warnings)
  set_target_properties(bgrid_mpi_fortran_test PROPERTIES
    Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fortran_test_modules)
  foreach(mode pairs errors)
    foreach(np 1 2 3 4)
      add_test(NAME mpi.fortran_${mode}.np${np}
        COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
                ${MPIEXEC_PREFLAGS} $<TARGET_FILE:bgrid_mpi_fortran_test> ${MPIEXEC_POSTFLAGS}
                ${mode})
      set_tests_properties(mpi.fortran_${mode}.np${np} PROPERTIES
        TIMEOUT 120
        PROCESSORS ${np}
        ENVIRONMENT "${bgrid_mpi_test_environment}")
    endforeach()
  endforeach()
endif()

# How it scales: the halo of 1 to 1024 ranks counted in one process, checked against real ranks.
add_subdirectory(scale)
