# End-to-end tests of legacy_sph: book runs with both searches, golden files, pair-set agreement
# of direct_find and link_list, Sod plateaus and conservation, effects switched off and on,
# scaled runs and bad input. Every test is named legacy.*; each one runs a program through
# run_case.cmake (see the options there) or is a Fortran test program with an exit status.

# The golden files, the file lists and the runner are shared with tests/dropin.
set(LEGACY_GOLDEN_DIR ${CMAKE_CURRENT_SOURCE_DIR}/golden CACHE INTERNAL "legacy golden files")
set(LEGACY_RUN_CASE ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake CACHE INTERNAL "legacy runner")
set(LEGACY_BOOK_FILES ini_xv.dat ini_state.dat ini_other.dat f_xv.dat f_state.dat f_other.dat
    CACHE INTERNAL "files of a book run")
set(LEGACY_VP_FILES xv_vp.dat state_vp.dat other_vp.dat CACHE INTERNAL "virtual-particle files")
set(LEGACY_CRASH_REGEX "runtime error|Backtrace|Segmentation|SIGSEGV|Program received signal"
    CACHE INTERNAL "output that means a crash")
set(golden ${LEGACY_GOLDEN_DIR})
set(book_files ${LEGACY_BOOK_FILES})
set(vp_files ${LEGACY_VP_FILES})

# legacy_case(<name> PROGRAM <target> [PREFIX <prefix>] [ENVIRONMENT <var=value>...]
#             [options of run_case.cmake]): the test <prefix>.<name> (prefix: legacy).
# The options go into a small CMake file, so that lists and regular expressions need no quoting.
function(legacy_case name)
  cmake_parse_arguments(PARSE_ARGV 1 a "EXPECT_FAIL"
    "PROGRAM;PREFIX;OUTDIR;SAME_AS;DIFFER_FROM;CLOSE_TO;RTOL;ATOL;TIMEOUT;SAME_SCREEN_AS"
    "INPUT;NAMELIST;ARGS;EXPECT_REGEX;REJECT_REGEX;FILES;CHECK;LINES_REGEX;ENVIRONMENT")
  if(NOT a_PREFIX)
    set(a_PREFIX legacy)
  endif()
  if(TARGET ${a_PROGRAM})
    set(content "set(PROGRAM \"$<TARGET_FILE:${a_PROGRAM}>\")\n")
  else()
    set(content "set(PROGRAM \"${a_PROGRAM}\")\n")
  endif()
  string(APPEND content "set(WORKDIR \"${CMAKE_CURRENT_BINARY_DIR}/work/${name}\")\n")
  string(APPEND content "set(COMPARE_DAT \"$<TARGET_FILE:legacy_compare_dat>\")\n")
  if(a_EXPECT_FAIL)
    string(APPEND content "set(EXPECT_FAIL ON)\n")
  endif()
  foreach(var OUTDIR SAME_AS DIFFER_FROM CLOSE_TO RTOL ATOL INPUT NAMELIST ARGS EXPECT_REGEX FILES
              CHECK LINES_REGEX SAME_SCREEN_AS)
    if(DEFINED a_${var})
      string(APPEND content "set(${var} [==[${a_${var}}]==])\n")
    endif()
  endforeach()
  string(APPEND content "set(REJECT_REGEX [==[${LEGACY_CRASH_REGEX};${a_REJECT_REGEX}]==])\n")
  string(REPLACE "@WORKDIR@" "${CMAKE_CURRENT_BINARY_DIR}/work/${name}" content "${content}")
  set(case_file ${CMAKE_CURRENT_BINARY_DIR}/cases/${name}.cmake)
  file(GENERATE OUTPUT ${case_file} CONTENT "${content}")
  add_test(NAME ${a_PREFIX}.${name}
    COMMAND ${CMAKE_COMMAND} -DCASE=${case_file} -P ${LEGACY_RUN_CASE})
  if(NOT a_TIMEOUT)
    set(a_TIMEOUT 120)
  endif()
  set_tests_properties(${a_PREFIX}.${name} PROPERTIES TIMEOUT ${a_TIMEOUT})
  if(a_ENVIRONMENT)
    set_tests_properties(${a_PREFIX}.${name} PROPERTIES ENVIRONMENT "${a_ENVIRONMENT}")
  endif()
endfunction()

# Small helper programs: numeric comparison of two output files, the Sod plateau check.
add_executable(legacy_compare_dat compare_dat.f)
add_executable(legacy_sod_plateau sod_plateau.f)
foreach(t legacy_compare_dat legacy_sod_plateau)
  target_link_libraries(${t} PRIVATE bgrid_warnings)
endforeach()

# The code without its main program, per scene, for the Fortran test programs.
legacy_sph_add_library(legacy_sph_shock_tube SCENE shock_tube NNPS 1)
legacy_sph_add_library(legacy_sph_shear_cavity SCENE shear_cavity NNPS 1)
foreach(scene shock_tube shear_cavity)
  add_executable(legacy_pair_agreement_${scene} pair_agreement.f)
  target_link_libraries(legacy_pair_agreement_${scene}
    PRIVATE legacy_sph_${scene} bgrid_exact_fp bgrid_warnings)
endforeach()
add_executable(legacy_conservation conservation.f)
target_link_libraries(legacy_conservation
  PRIVATE legacy_sph_shock_tube bgrid_exact_fp bgrid_warnings)

# ---- Book runs: the book's set-up, with each search method -------------------------------------
# The direct runs write the golden files byte for byte. link_list sums the pairs in another order,
# so its runs are compared within a round-off tolerance.
set(table_regex "time: neighbour_search +[0-9]+\\.[0-9]+ s" "time: density +[0-9.]+ s"
                "time: internal_force +[0-9.]+ s" "time: rest +-?[0-9.]+ s"
                "time: total +[0-9.]+ s")
legacy_case(shock_tube.direct.book PROGRAM shock_tube_direct INPUT 40 0
  EXPECT_REGEX "search: direct_find" "effect: artificial_viscosity +on" "effect: viscosity +off"
               ${table_regex} "time: artificial_viscosity +[0-9.]+ s"
  REJECT_REGEX "time: (viscosity|external_force|average_velocity|virtual_particles|artificial_heat)"
  FILES ${book_files} SAME_AS ${golden}/shock_tube)
legacy_case(shock_tube.linklist.book PROGRAM shock_tube_linklist INPUT 40 0
  EXPECT_REGEX "search: link_list" ${table_regex}
  FILES ${book_files} CLOSE_TO ${golden}/shock_tube RTOL 1e-6 ATOL 1e-12)
# The original program's screen output at step 100 of the cavity, as its specification records
# it, is an oracle independent of our golden files: statistics and monitored particle 1600.
set(LEGACY_CAVITY_STEP100_REGEX
  "current number of time step = +100 +current time= +4\\.99999989E-03"
  "Particle: +42 +maximal interactions: +20" "Particle: +1601 +minimal interactions: +9"
  "Average : +12\\.5979166" "Total pairs : +12094" "Particles with no interactions: +0"
  "0\\.224808E\\+01  0\\.000000E\\+00  -\\.995458E\\+01  -\\.770650E\\+01"
  "0\\.987520E-03  0\\.648316E-06  -\\.770650E\\+01"
  CACHE INTERNAL "the original's screen output at step 100 of the book cavity")
set(book_step100_regex ${LEGACY_CAVITY_STEP100_REGEX})
legacy_case(shear_cavity.direct.book PROGRAM shear_cavity_direct INPUT 500 0
  EXPECT_REGEX "search: direct_find" "density: summation, normalised" ${table_regex}
               ${book_step100_regex}
               "time: virtual_particles +[0-9.]+ s" "time: viscosity +[0-9.]+ s"
               "time: external_force +[0-9.]+ s" "time: average_velocity +[0-9.]+ s"
               "Total pairs : +12094"
  REJECT_REGEX "time: (artificial_viscosity|artificial_heat|smoothing_length)"
  FILES ${book_files} ${vp_files} SAME_AS ${golden}/shear_cavity)
legacy_case(shear_cavity.linklist.book PROGRAM shear_cavity_linklist INPUT 500 0
  EXPECT_REGEX "search: link_list" ${table_regex} "Total pairs : +12094"
               ${book_step100_regex}
  FILES ${book_files} ${vp_files} CLOSE_TO ${golden}/shear_cavity RTOL 1e-6 ATOL 1e-15)

# A stdin run longer than the 100 steps the tube's link_list grid is first sized for: the grid
# grows before the segment (geom_reach), so the gas never leaves it; direct_find is the oracle.
legacy_case(shock_tube.direct.long PROGRAM shock_tube_direct INPUT 400 0
  FILES f_xv.dat f_state.dat)
legacy_case(shock_tube.linklist.long PROGRAM shock_tube_linklist INPUT 400 0
  REJECT_REGEX "out of range"
  FILES f_xv.dat f_state.dat CLOSE_TO ${CMAKE_CURRENT_BINARY_DIR}/work/shock_tube.direct.long/data
  RTOL 1e-6 ATOL 1e-12)
set_tests_properties(legacy.shock_tube.linklist.long PROPERTIES
  DEPENDS legacy.shock_tube.direct.long)

# Spec §2.4: with the single-precision literals, the first particle row of the cavity sits just
# beyond the wall force's reach rr0 at step 1, so particle 1600's external acceleration is 0 at
# step 1 and switches on at step 2 (a second fact of the original's behaviour, independent of
# our golden files).
legacy_case(shear_cavity.wall_force_switches_on_at_step_2 PROGRAM shear_cavity_direct
  NAMELIST "&run steps = 2, print_step = 1 /"
  EXPECT_REGEX "time step = +1 .*Information for particle \\*+ +1600\n[^\n]*\n +[-0-9.E+]+  0\\.000000E\\+00  0\\.000000E\\+00 .*time step = +2 "
               "time step = +2 .*Information for particle \\*+ +1600\n[^\n]*\n +[-0-9.E+]+  0\\.000000E\\+00  -\\.[1-9][0-9]*E\\+0[0-9] ")

# "Run more" continues the step count, the clock and the leap-frog: 20 + 20 steps equal 40.
legacy_case(shock_tube.run_more_continues PROGRAM shock_tube_direct INPUT 20 1 20 0
  EXPECT_REGEX "Are you going to run more"
  FILES f_xv.dat f_state.dat f_other.dat SAME_AS ${golden}/shock_tube)

# ---- Pair sets: direct_find and link_list agree at every step ----------------------------------
legacy_case(pairs.shock_tube.book PROGRAM legacy_pair_agreement_shock_tube
  NAMELIST "&run steps = 40, output_dir = '@WORKDIR@' /" OUTDIR @WORKDIR@
  EXPECT_REGEX "step 1: 4935 pairs" "pair sets agree at all 41 searches")
legacy_case(pairs.shock_tube.scaled PROGRAM legacy_pair_agreement_shock_tube
  NAMELIST "&run n = 1000, dt = 0.00015, steps = 100, output_dir = '@WORKDIR@' /"
  OUTDIR @WORKDIR@ EXPECT_REGEX "pair sets agree at all 101 searches")
legacy_case(pairs.shear_cavity.book PROGRAM legacy_pair_agreement_shear_cavity
  NAMELIST "&run steps = 500, output_dir = '@WORKDIR@' /" OUTDIR @WORKDIR@
  EXPECT_REGEX "step 1: 9026 pairs" "step 100: 12094 pairs" "pair sets agree at all 501 searches")
legacy_case(pairs.shear_cavity.scaled PROGRAM legacy_pair_agreement_shear_cavity
  NAMELIST "&run n = 50, steps = 20, output_dir = '@WORKDIR@' /" OUTDIR @WORKDIR@
  EXPECT_REGEX "pair sets agree at all 21 searches")

# ---- Physics: Sod plateaus, conservation -------------------------------------------------------
legacy_case(shock_tube.sod_plateaus PROGRAM shock_tube_direct INPUT 40 0
  CHECK $<TARGET_FILE:legacy_sod_plateau>)
legacy_case(shock_tube.conservation PROGRAM legacy_conservation
  NAMELIST "&run steps = 40, output_dir = '@WORKDIR@' /" OUTDIR @WORKDIR@
  EXPECT_REGEX "relative energy drift")

# ---- Effects: switched off means never entered; switched on changes the result ----------------
legacy_sph_add_program(legacy_trap_shock_tube SCENE shock_tube
  REPLACE virt_part.f traps/virt_part.f viscosity.f traps/viscosity.f
          external_force.f traps/external_force.f hsml.f traps/hsml.f
          art_heat.f traps/art_heat.f av_vel.f traps/av_vel.f)
legacy_sph_add_program(legacy_trap_shear_cavity SCENE shear_cavity
  REPLACE art_visc.f traps/art_visc.f hsml.f traps/hsml.f art_heat.f traps/art_heat.f)
legacy_sph_add_program(legacy_trap_shock_tube_enabled SCENE shock_tube
  REPLACE art_visc.f traps/art_visc.f)
legacy_sph_add_program(legacy_trap_shear_cavity_enabled SCENE shear_cavity
  REPLACE av_vel.f traps/av_vel.f)
legacy_sph_add_program(legacy_shock_tube_heat SCENE shock_tube PARAMS heat_artificial=.true.)
legacy_sph_add_program(legacy_shear_cavity_no_xsph SCENE shear_cavity
  PARAMS average_velocity=.false.)

legacy_case(effects.shock_tube.off_never_entered PROGRAM legacy_trap_shock_tube INPUT 40 0
  REJECT_REGEX "trap:" FILES ${book_files} SAME_AS ${golden}/shock_tube)
legacy_case(effects.shear_cavity.off_never_entered PROGRAM legacy_trap_shear_cavity INPUT 500 0
  REJECT_REGEX "trap:" FILES ${book_files} ${vp_files} SAME_AS ${golden}/shear_cavity)
legacy_case(effects.shock_tube.trap_fires_when_on PROGRAM legacy_trap_shock_tube_enabled
  INPUT 40 0 EXPECT_FAIL EXPECT_REGEX "trap: art_visc entered")
legacy_case(effects.shear_cavity.trap_fires_when_on PROGRAM legacy_trap_shear_cavity_enabled
  INPUT 500 0 EXPECT_FAIL EXPECT_REGEX "trap: av_vel entered")
legacy_case(effects.shock_tube.heat_changes_result PROGRAM legacy_shock_tube_heat INPUT 40 0
  EXPECT_REGEX "effect: artificial_heat +on" "time: artificial_heat +[0-9.]+ s"
  FILES f_xv.dat f_state.dat DIFFER_FROM ${golden}/shock_tube)
legacy_case(effects.shear_cavity.no_xsph_changes_result PROGRAM legacy_shear_cavity_no_xsph
  INPUT 500 0 EXPECT_REGEX "effect: average_velocity +off"
  REJECT_REGEX "time: average_velocity"
  FILES f_xv.dat DIFFER_FROM ${golden}/shear_cavity)

# The other effects the book leaves off, switched on in a scene: listed as on, timed, and the
# saved state is no longer the book's. "<scene>|<parameter>=<value>[,...]|<effect name>". (The
# tube's viscosity is no test: viscosity gives a gas eta = 0, so the result cannot change; its
# external force acts only with gravity, as there are no wall particles.)
foreach(entry "shock_tube|ex_force=.true.,self_gravity=.true.|external_force"
              "shock_tube|average_velocity=.true.|average_velocity"
              "shock_tube|sle=1|smoothing_length"
              "shear_cavity|visc_artificial=.true.|artificial_viscosity"
              "shear_cavity|heat_artificial=.true.|artificial_heat")
  string(REPLACE "|" ";" entry "${entry}")
  list(GET entry 0 scene)
  list(GET entry 1 param)
  string(REPLACE "," ";" param "${param}")
  list(GET entry 2 effect)
  if(scene STREQUAL shock_tube)
    set(steps 40)
  else()
    set(steps 500)
  endif()
  legacy_sph_add_program(legacy_${scene}_with_${effect} SCENE ${scene} PARAMS ${param})
  legacy_case(effects.${scene}.${effect}_changes_result PROGRAM legacy_${scene}_with_${effect}
    INPUT ${steps} 0 EXPECT_REGEX "effect: ${effect} +on" "time: ${effect} +[0-9.]+ s"
    FILES f_xv.dat f_state.dat f_other.dat DIFFER_FROM ${golden}/${scene})
endforeach()

# ---- Scaled runs (the bounding-grid paper's Tables 1 and 2, shortened) -------------------------
# Shock tube, 1000 particles: the tube is 3.0 long, from -1.5 (f = 2.5) to 1.5.
legacy_case(shock_tube.scaled PROGRAM shock_tube_direct
  NAMELIST "&run n = 1000, dt = 0.00015, steps = 100, print_step = 50 /"
  EXPECT_REGEX "Total number of particles +1000" "current number of time step = +100"
  LINES_REGEX "ini_xv.dat|^ +1 +-\\.15000001E\\+01 " "ini_xv.dat|^  1000  0\\.15000001E\\+01 "
              "ini_xv.dat|^   800  -\\.18750001E-02 "
  FILES f_xv.dat f_state.dat f_other.dat)
legacy_case(shock_tube.scaled_linklist PROGRAM shock_tube_linklist
  NAMELIST "&run n = 1000, dt = 0.00015, steps = 100, print_step = 50 /"
  FILES f_xv.dat f_state.dat CLOSE_TO ${CMAKE_CURRENT_BINARY_DIR}/work/shock_tube.scaled/data
  RTOL 1e-6 ATOL 1e-12)
set_tests_properties(legacy.shock_tube.scaled_linklist PROPERTIES
  DEPENDS legacy.shock_tube.scaled)
# Cavity, 50 by 50 particles: side 1.25e-3, 400 virtual particles, files in output_dir.
legacy_case(shear_cavity.scaled PROGRAM shear_cavity_direct
  NAMELIST "&run n = 50, steps = 20, print_step = 20, save_step = 10,"
            "output_dir = '@WORKDIR@' /"
  OUTDIR @WORKDIR@
  EXPECT_REGEX "Total number of particles +2500" "Number of virtual particles: +400"
  LINES_REGEX "xv_vp.dat|^ +400$"
              "xv_vp.dat|^   2501  0\\.00000000E\\+00  0\\.12500001E-02  0\\.10000000E-02 "
              "ini_xv.dat|^  2500  0\\.12375001E-02  0\\.12375001E-02 "
  FILES f_xv.dat f_state.dat f_other.dat ${vp_files})

# ---- Bad input: a one-line message naming the problem, a non-zero exit, no crash ---------------
function(legacy_bad name program namelist regex)
  legacy_case(bad_input.${name} PROGRAM ${program} NAMELIST "${namelist}" INPUT 10 0
    EXPECT_FAIL EXPECT_REGEX "^ >>> ERROR <<< : [^\n]*${regex}[^\n]*\n$")
endfunction()
legacy_bad(missing_output_dir shock_tube_direct "&run steps = 1, output_dir = 'no/such/dir' /"
  "output directory no/such/dir does not exist")
legacy_bad(unwritable_output_dir shock_tube_direct "&run steps = 1, output_dir = '/proc' /"
  "output directory /proc is not writable")
legacy_bad(output_dir_is_a_file shock_tube_direct "&run steps = 1, output_dir = 'run.nml' /"
  "output directory run.nml is not a directory")
legacy_bad(unknown_key shock_tube_direct "&run n = 400, colour = 3 /"
  "namelist file run.nml: .*colour")
legacy_bad(wrong_type shock_tube_direct "&run n = 'many' /" "namelist file run.nml: ")
legacy_bad(no_run_group shock_tube_direct "&walk n = 400 /" "no complete &run group")
legacy_bad(shock_tube_n_not_multiple_of_5 shock_tube_direct "&run n = 401 /"
  "n = 401 is not allowed")
legacy_bad(shock_tube_n_zero shock_tube_direct "&run n = 0 /" "n = 0 is not allowed")
legacy_bad(shock_tube_over_maxn shock_tube_direct "&run n = 12005 /"
  "n = 12005 needs 12005 particles .*over maxn = 12000")
legacy_bad(shear_cavity_n_too_small shear_cavity_direct "&run n = 1 /" "n = 1 is not allowed")
legacy_bad(shear_cavity_over_maxn shear_cavity_direct "&run n = 1001 /"
  "n = 1001 needs 1010009 particles .*over maxn = 1010000")
legacy_bad(dt_not_positive shock_tube_direct "&run dt = -0.001 /" "dt must be positive")
legacy_bad(steps_negative shock_tube_direct "&run steps = -3 /" "steps must not be negative")
legacy_bad(print_step_zero shock_tube_direct "&run print_step = 0 /"
  "print_step must be at least 1")
legacy_bad(save_step_zero shear_cavity_direct "&run save_step = 0 /" "save_step must be at least 1")
legacy_case(bad_input.missing_namelist_file PROGRAM shock_tube_direct ARGS no_such.nml
  EXPECT_FAIL EXPECT_REGEX "^ >>> ERROR <<< : cannot open the namelist file no_such.nml\n$")
legacy_case(bad_input.no_steps_on_stdin PROGRAM shock_tube_direct
  EXPECT_FAIL EXPECT_REGEX " >>> ERROR <<< : cannot read the number of time steps")
legacy_case(bad_input.two_arguments PROGRAM shock_tube_direct ARGS a.nml b.nml
  EXPECT_FAIL EXPECT_REGEX " >>> ERROR <<< : usage: .*shock_tube_direct \\[run.nml\\]")

# ---- The plain Makefile builds the same program, with the same bits --------------------------
find_program(LEGACY_GNU_MAKE NAMES gmake make)
if(LEGACY_GNU_MAKE)
  set(make_build ${CMAKE_CURRENT_BINARY_DIR}/make_build)
  add_test(NAME legacy.makefile.build
    COMMAND ${LEGACY_GNU_MAKE} -C ${LEGACY_SPH_DIR} -j2 BUILD=${make_build} shock_tube_direct)
  set_tests_properties(legacy.makefile.build PROPERTIES FIXTURES_SETUP legacy_makefile)
  legacy_case(makefile.shock_tube_book PROGRAM ${make_build}/bin/shock_tube_direct INPUT 40 0
    FILES ${book_files} SAME_AS ${golden}/shock_tube)
  set_tests_properties(legacy.makefile.shock_tube_book PROPERTIES FIXTURES_REQUIRED legacy_makefile)
endif()
