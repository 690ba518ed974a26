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
# set (mpi.fortran_pairs), and its errors, agreed on every rank (mpi.fortran_errors); the
# installed module used by a Fortran program built with CMake (mpi.install_fortran_consumer).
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
  # The installed module from outside, in Fortran: CMake's bgrid::fortran_mpi.
  add_test(NAME mpi.install_fortran_consumer
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_fortran_consumer
            -DFC=${CMAKE_Fortran_COMPILER} -DMPIEXEC=${MPIEXEC_EXECUTABLE}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/install_fortran_consumer.cmake)
  set_tests_properties(mpi.install_fortran_consumer PROPERTIES
    TIMEOUT 300
    RESOURCE_LOCK install
    ENVIRONMENT "${bgrid_mpi_test_environment}")
endif()

# The book's program over MPI ranks (legacy_sph/mpi/) against the one-process programs, every
# output file byte for byte: mpi.<scene>_np<P> for the book runs (the tube's 40 steps, the
# cavity's 500) and mpi.<scene>_scaled_np<P> for the 10,000-particle tube (100 steps) and the
# 200 x 200 cavity (20 steps), with numbered copies of every save and, for the cavity, the VTK
# files, on P = 1..4 ranks, and mpi.far_tube_np3, mpi.coincident_cavity_np2 for two hard cases.
# A fixture runs the one-process programs once, with direct_find and with the drop-in, which
# must agree (the scaled cavity with the drop-in only: direct_find's O(N^2) search of 41,600
# particles would take minutes). The partition interval differs between the tests (1, 3, 5, 7,
# the default 10), since the files must not depend on it; a partition at every step, the
# dearest, runs on the tubes.
if(TARGET shock_tube_mpi AND TARGET shear_cavity_mpi)
  set(sph_dir ${CMAKE_CURRENT_BINARY_DIR}/sph)
  file(WRITE ${sph_dir}/tube_scaled.nml
    "&run n = 10000, dt = 0.00015, steps = 100, save_step = 25, series = .true. /\n")
  file(WRITE ${sph_dir}/cavity_scaled.nml
    "&run n = 200, refine = .true., steps = 20, save_step = 10, series = .true., vtk = .true. /\n")
  # Two hard cases of tests/accuracy (its one-process programs are the references), with the
  # stability guard on, which then checks the gathered state at every step on rank 0.
  legacy_sph_mpi_program(hard_far_tube_mpi SCENE far_tube)
  legacy_sph_mpi_program(hard_coincident_cavity_mpi SCENE coincident_cavity)
  file(WRITE ${sph_dir}/far_tube.nml "&run steps = 40, save_step = 20, guard = 0.01 /\n")
  file(WRITE ${sph_dir}/coincident_cavity.nml
    "&run steps = 200, save_step = 100, guard = 0.01, speed_guard = 10 /\n")
  # case|MPI program|stdin lines or -|namelist or -|reference programs|ranks:interval,... (lists
  # with commas, which the script takes as separators, so that no argument holds a semicolon)
  set(sph_cases
    "shock_tube|shock_tube_mpi|40,0|-|shock_tube_direct,shock_tube_bgrid|1:10,2:1,3:7,4:10"
    "shear_cavity|shear_cavity_mpi|500,0|-|shear_cavity_direct,shear_cavity_bgrid|1:10,2:7,3:10,4:10"
    "shock_tube_scaled|shock_tube_mpi|-|tube_scaled.nml|shock_tube_direct,shock_tube_bgrid|1:10,2:7,3:1,4:10"
    "shear_cavity_scaled|shear_cavity_mpi|-|cavity_scaled.nml|shear_cavity_bgrid|1:10,2:10,3:7,4:10"
    "far_tube|hard_far_tube_mpi|-|far_tube.nml|hard_far_tube_direct,hard_far_tube_bgrid|3:1"
    "coincident_cavity|hard_coincident_cavity_mpi|-|coincident_cavity.nml|hard_coincident_cavity_direct,hard_coincident_cavity_bgrid|2:10")
  foreach(case IN LISTS sph_cases)
    string(REPLACE "|" ";" fields "${case}")
    list(GET fields 0 name)
    list(GET fields 1 program)
    list(GET fields 2 input)
    list(GET fields 3 nml)
    list(GET fields 4 refs)
    list(GET fields 5 runs)
    set(io "")
    if(NOT input STREQUAL "-")
      list(APPEND io -DSTDIN=${input})
    endif()
    if(NOT nml STREQUAL "-")
      list(APPEND io -DNML=${sph_dir}/${nml})
    endif()
    set(work ${sph_dir}/${name})
    set(programs "")
    set(ref_dirs "")
    set(k 0)
    string(REPLACE "," ";" refs "${refs}")
    foreach(ref IN LISTS refs)
      math(EXPR k "${k} + 1")
      string(APPEND programs ",$<TARGET_FILE:${ref}>")
      string(APPEND ref_dirs ",${work}/ref_${k}")
    endforeach()
    add_test(NAME mpi.${name}_reference
      COMMAND ${CMAKE_COMMAND} -DMODE=reference -DWORK=${work} -DPROGRAMS=${programs} ${io}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/sph_mpi_run.cmake)
    set_tests_properties(mpi.${name}_reference PROPERTIES
      TIMEOUT 120
      FIXTURES_SETUP mpi_${name})
    string(REPLACE "," ";" runs "${runs}")
    foreach(run IN LISTS runs)
      string(REPLACE ":" ";" run "${run}")
      list(GET run 0 np)
      list(GET run 1 every)
      add_test(NAME mpi.${name}_np${np}
        COMMAND ${CMAKE_COMMAND} -DMODE=mpi -DWORK=${work} -DPROGRAM=$<TARGET_FILE:${program}>
                -DNP=${np} -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DEVERY=${every}
                -DREFS=${ref_dirs} ${io} -P ${CMAKE_CURRENT_SOURCE_DIR}/sph_mpi_run.cmake)
      set_tests_properties(mpi.${name}_np${np} PROPERTIES
        TIMEOUT 180
        PROCESSORS ${np}
        FIXTURES_REQUIRED mpi_${name}
        ENVIRONMENT "${bgrid_mpi_test_environment}")
    endforeach()
  endforeach()

  # The "run more?" answer over MPI: 20 steps, then 20 more, give the files of 40 in one go.
  add_test(NAME mpi.shock_tube_run_more_np2
    COMMAND ${CMAKE_COMMAND} -DMODE=mpi -DWORK=${sph_dir}/shock_tube_run_more
            -DPROGRAM=$<TARGET_FILE:shock_tube_mpi> -DNP=2 -DMPIEXEC=${MPIEXEC_EXECUTABLE}
            -DEVERY=3 -DREFS=${sph_dir}/shock_tube/ref_1,${sph_dir}/shock_tube/ref_2
            -DSTDIN=20,1,20,0 -P ${CMAKE_CURRENT_SOURCE_DIR}/sph_mpi_run.cmake)
  set_tests_properties(mpi.shock_tube_run_more_np2 PROPERTIES
    TIMEOUT 180
    PROCESSORS 2
    FIXTURES_REQUIRED mpi_shock_tube
    ENVIRONMENT "${bgrid_mpi_test_environment}")

  # The guards on the gathered state: the cavity at 3 times the book's dt, saved at every step,
  # stops at the same step with the same message, having written the same files.
  file(WRITE ${sph_dir}/cavity_guard.nml
    "&run dt = 1.5e-4, steps = 200, save_step = 1, guard = 0.01, speed_guard = 10.0 /\n")
  set(work ${sph_dir}/cavity_guard)
  add_test(NAME mpi.shear_cavity_guard_reference
    COMMAND ${CMAKE_COMMAND} -DMODE=reference -DWORK=${work} -DEXPECT_FAIL=1
            -DPROGRAMS=$<TARGET_FILE:shear_cavity_bgrid> -DNML=${sph_dir}/cavity_guard.nml
            -P ${CMAKE_CURRENT_SOURCE_DIR}/sph_mpi_run.cmake)
  set_tests_properties(mpi.shear_cavity_guard_reference PROPERTIES
    TIMEOUT 120
    FIXTURES_SETUP mpi_shear_cavity_guard)
  add_test(NAME mpi.shear_cavity_guard_np3
    COMMAND ${CMAKE_COMMAND} -DMODE=mpi -DWORK=${work} -DEXPECT_FAIL=1
            -DPROGRAM=$<TARGET_FILE:shear_cavity_mpi> -DNP=3 -DMPIEXEC=${MPIEXEC_EXECUTABLE}
            -DEVERY=5 -DREFS=${work}/ref_1 -DNML=${sph_dir}/cavity_guard.nml
            -P ${CMAKE_CURRENT_SOURCE_DIR}/sph_mpi_run.cmake)
  set_tests_properties(mpi.shear_cavity_guard_np3 PROPERTIES
    TIMEOUT 180
    PROCESSORS 3
    FIXTURES_REQUIRED mpi_shear_cavity_guard
    ENVIRONMENT "${bgrid_mpi_test_environment}")

  # legacy_sph/mpi/ replaces the book's main program, time integration and step: every routine
  # the book's call is called there too, or replaced on purpose (a hook added later to the book's
  # step would otherwise be silently missing over MPI).
  add_test(NAME mpi.driver_follows_book
    COMMAND ${CMAKE_COMMAND} -DLEGACY_DIR=${PROJECT_SOURCE_DIR}/legacy_sph
            -P ${CMAKE_CURRENT_SOURCE_DIR}/driver_calls.cmake)

  # A bad partition interval stops every rank with one line (and no rank waits).
  add_test(NAME mpi.shock_tube_bad_interval_np2
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe
            $<TARGET_FILE:shock_tube_mpi>)
  set_tests_properties(mpi.shock_tube_bad_interval_np2 PROPERTIES
    TIMEOUT 60
    PROCESSORS 2
    PASS_REGULAR_EXPRESSION "ERROR <<< : SPH_MPI_PARTITION_EVERY = 0 is not a step count >= 1"
    ENVIRONMENT "${bgrid_mpi_test_environment};SPH_MPI_PARTITION_EVERY=0")
endif()

# How it scales: the halo of 1 to 1024 ranks counted in one process, checked against real ranks.
add_subdirectory(scale)
