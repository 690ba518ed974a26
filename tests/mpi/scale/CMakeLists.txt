# How bgrid_mpi scales (README, "How it scales"): bgrid_mpi_halo_volume counts the halo of 1 to
# 1024 ranks in one process with the library's own partition and ghost selection;
# bgrid_mpi_step_time times the distributed part of a cavity step; run.sh writes results/ and
# the plots. mpi.halo_volume_matches_ranks checks the in-process halo against real ranks.
# (Included from tests/mpi/CMakeLists.txt, which returns first when MPI is off.)
set(bgrid_mpi_internal_dir ${PROJECT_SOURCE_DIR}/cpp/mpi/src)

add_executable(bgrid_mpi_halo_volume halo_volume.cpp)
target_include_directories(bgrid_mpi_halo_volume PRIVATE ${bgrid_mpi_internal_dir})
target_link_libraries(bgrid_mpi_halo_volume PRIVATE bgrid_mpi_static bgrid_warnings bgrid_exact_fp
                      bgrid_native)
target_compile_definitions(bgrid_mpi_halo_volume PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)

add_executable(bgrid_mpi_halo_check halo_check.cpp)
target_include_directories(bgrid_mpi_halo_check PRIVATE ${bgrid_mpi_internal_dir})
target_link_libraries(bgrid_mpi_halo_check PRIVATE bgrid_mpi_static bgrid_warnings bgrid_exact_fp
                      bgrid_native)
target_compile_definitions(bgrid_mpi_halo_check PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)

add_executable(bgrid_mpi_step_time step_time.c)
target_link_libraries(bgrid_mpi_step_time PRIVATE bgrid_mpi bgrid_warnings bgrid_native)
target_compile_options(bgrid_mpi_step_time PRIVATE -Wall -Wextra)

# One mpiexec of 4 processes; the check splits them into communicators of 1, 2, 3 and 4 ranks.
add_test(NAME mpi.halo_volume_matches_ranks
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 4 --oversubscribe ${MPIEXEC_PREFLAGS}
          $<TARGET_FILE:bgrid_mpi_halo_check> ${MPIEXEC_POSTFLAGS})
set_tests_properties(mpi.halo_volume_matches_ranks PROPERTIES
  TIMEOUT 120
  PROCESSORS 4
  ENVIRONMENT "${bgrid_mpi_test_environment}")
