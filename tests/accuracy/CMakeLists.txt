# What accuracy costs in time, and hard cases that stay stable: the reference solutions
# (exact Riemann solver with free ends, steady cavity at Re = 1), the error tools that read the
# drivers' files, the programs of the accuracy study, and the tests accuracy.* and hard.*.
# The study itself (study/run_study.sh) runs outside CTest.

# ---- References and error tools (C++) ----------------------------------------------------------
add_library(accuracy_core STATIC
  src/riemann.cpp src/tube_error.cpp src/particle_files.cpp src/cavity_reference.cpp)
target_include_directories(accuracy_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(accuracy_core PUBLIC Eigen3::Eigen PRIVATE bgrid_warnings)

foreach(tool tube_error cavity_reference cavity_error)
  add_executable(accuracy_${tool} tools/${tool}_main.cpp)
  target_link_libraries(accuracy_${tool} PRIVATE accuracy_core bgrid_warnings)
endforeach()

add_executable(accuracy_unit_tests
  unit/riemann_test.cpp unit/cavity_reference_test.cpp unit/particle_files_test.cpp)
target_link_libraries(accuracy_unit_tests PRIVATE accuracy_core GTest::gtest_main bgrid_warnings)
gtest_discover_tests(accuracy_unit_tests TEST_PREFIX accuracy. DISCOVERY_TIMEOUT 60)

# ---- The drivers of the study and the hard cases ------------------------------------------------
# The three searches compile the same sources against the same param.inc: direct_find (nnps = 1),
# link_list (nnps = 2) and bgrid's drop-in. shock_tube_fine has room for N = 400 k up to k = 256
# (run with the namelist's refine); the kernel and artificial-heat variants go with bgrid.
legacy_sph_add_program(accuracy_tube_direct SCENE shock_tube_fine NNPS 1)
legacy_sph_add_program(accuracy_tube_linklist SCENE shock_tube_fine NNPS 2)
legacy_sph_bgrid_program(accuracy_tube_bgrid SCENE shock_tube_fine NNPS 1)
legacy_sph_bgrid_program(accuracy_tube_bgrid_quintic SCENE shock_tube_fine NNPS 1 PARAMS skf=3)
legacy_sph_bgrid_program(accuracy_tube_bgrid_heat SCENE shock_tube_fine NNPS 1
  PARAMS heat_artificial=.true.)
# The tube's h against its spacing (namelist h_factor, study/tube_pareto.sh) with the Gaussian
# (skf = 2) and the quintic (skf = 3) for each search; the cubic spline is the programs above.
foreach(k gauss:2 quintic:3)
  string(REPLACE ":" ";" k ${k})
  list(GET k 0 name)
  list(GET k 1 skf)
  legacy_sph_add_program(accuracy_tube_direct_${name} SCENE shock_tube_fine NNPS 1 PARAMS skf=${skf})
  legacy_sph_add_program(accuracy_tube_linklist_${name} SCENE shock_tube_fine NNPS 2
    PARAMS skf=${skf})
endforeach()
legacy_sph_bgrid_program(accuracy_tube_bgrid_gauss SCENE shock_tube_fine NNPS 1 PARAMS skf=2)
legacy_sph_add_program(accuracy_cavity_direct SCENE shear_cavity NNPS 1)
legacy_sph_add_program(accuracy_cavity_linklist SCENE shear_cavity NNPS 2)
legacy_sph_bgrid_program(accuracy_cavity_bgrid SCENE shear_cavity NNPS 1)
# The cavity's variants of the search for the cause of its missing convergence (study/
# cavity_causes.sh): one switch changed from the book scene each. The time step and the sound
# speed are namelist settings (dt, sound_scale) of accuracy_cavity_bgrid.
legacy_sph_bgrid_program(accuracy_cavity_bgrid_no_xsph SCENE cavity_no_xsph NNPS 1)
legacy_sph_bgrid_program(accuracy_cavity_bgrid_art_visc SCENE cavity_art_visc NNPS 1)
# The wall variants: two and three rows of virtual particles, three rows with no-slip (mirrored)
# velocities, the wall force's D scaled with the spacing; and the book cavity with the force
# probe on (probe.dat: the parts of the velocity change of every particle faster than 1.2 U).
foreach(v rows2 rows3 rows3_mirror wall_d)
  legacy_sph_bgrid_program(accuracy_cavity_bgrid_${v} SCENE cavity_${v} NNPS 1)
endforeach()
legacy_sph_bgrid_program(accuracy_cavity_bgrid_probe SCENE shear_cavity NNPS 1
  PARAMS probe_speed=1.2d0)
# The cavity that converges (study/cavity_converging.sh), with each of the three searches.
legacy_sph_add_program(accuracy_cavity_conv_direct SCENE shear_cavity_converging NNPS 1)
legacy_sph_add_program(accuracy_cavity_conv_linklist SCENE shear_cavity_converging NNPS 2)
legacy_sph_bgrid_program(accuracy_cavity_conv_bgrid SCENE shear_cavity_converging NNPS 1)
add_executable(accuracy_check_run tools/check_run_main.cpp)
target_link_libraries(accuracy_check_run PRIVATE accuracy_core bgrid_warnings)

# The hard cases: each scene switches on only what it needs (see its param.inc).
foreach(scene strong_shock double_rarefaction coincident_tube coincident_cavity far_tube
        far_cavity)
  legacy_sph_bgrid_program(hard_${scene}_bgrid SCENE ${scene} NNPS 1)
endforeach()
legacy_sph_add_program(hard_coincident_tube_direct SCENE coincident_tube NNPS 1)
legacy_sph_add_program(hard_coincident_cavity_direct SCENE coincident_cavity NNPS 1)
legacy_sph_add_program(hard_far_tube_direct SCENE far_tube NNPS 1)

# ---- Tests -------------------------------------------------------------------------------------
# Every run is a test of its own (run.sh) that sets up a fixture; the checks read its files.
set(hard_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(run_sh ${CMAKE_CURRENT_SOURCE_DIR}/hard/run.sh)
set(check $<TARGET_FILE:accuracy_check_run>)

# accuracy_run(<name> <program> <namelist keys> [EXPECT <regex>]): the test <name>.run, in
# work/<name>, fixture <name>.
function(accuracy_run name program keys)
  cmake_parse_arguments(PARSE_ARGV 3 a "" "EXPECT;TIMEOUT" "")
  if(TARGET ${program})
    set(program $<TARGET_FILE:${program}>)
  endif()
  add_test(NAME ${name}.run COMMAND sh ${run_sh} ${hard_work}/${name} ${program} "${keys}" ${a_EXPECT})
  if(NOT a_TIMEOUT)
    set(a_TIMEOUT 60)
  endif()
  set_tests_properties(${name}.run PROPERTIES FIXTURES_SETUP ${name} TIMEOUT ${a_TIMEOUT})
endfunction()

# accuracy_check(<test> <fixtures> <command>...): a check of the runs of the fixtures.
function(accuracy_check test fixtures)
  add_test(NAME ${test} COMMAND ${ARGN})
  set_tests_properties(${test} PROPERTIES FIXTURES_REQUIRED "${fixtures}" TIMEOUT 60)
endfunction()

# accuracy_same_files(<test> <dir-a> <dir-b> <fixtures>): f_xv, f_state and f_other identical.
function(accuracy_same_files test a b fixtures)
  add_test(NAME ${test} COMMAND ${CMAKE_COMMAND} -E chdir ${hard_work} sh -c
    "cmp ${a}/f_xv.dat ${b}/f_xv.dat && cmp ${a}/f_state.dat ${b}/f_state.dat && cmp ${a}/f_other.dat ${b}/f_other.dat && echo identical")
  set_tests_properties(${test} PROPERTIES FIXTURES_REQUIRED "${fixtures}" TIMEOUT 60)
endfunction()

# The book runs, the oracles of the hard cases that add particles to them.
accuracy_run(hard.book_tube shock_tube_bgrid "steps = 40")
accuracy_run(hard.book_cavity shear_cavity_bgrid "steps = 200")

# CI accuracy check: the book shock tube (N = 400, t = 0.2) against the exact solution with free
# ends, L1 over [-0.35, 0.38]. The bounds are about 15 % above the measured L1 of this scheme
# (rho 1.05e-2, p 1.14e-2, v 1.61e-2, e 2.20e-2), a tenth of the jump of each quantity.
accuracy_check(accuracy.shock_tube_l1 hard.book_tube
  $<TARGET_FILE:accuracy_tube_error> --time 0.2 --dt 0.005 --max rho=0.012,p=0.013,v=0.0185,e=0.025
  ${hard_work}/hard.book_tube)
# The reference of the cavity: second-order grid convergence, Burggraf's psi_min and centre.
add_test(NAME accuracy.cavity_reference_convergence
  COMMAND accuracy_cavity_reference --check)
set_tests_properties(accuracy.cavity_reference_convergence PROPERTIES TIMEOUT 120)

# Strong shock, p_L / p_R = 1e4: no NaN, rho > 0, e >= 0, mass exact, momentum to the files'
# round-off (no walls), energy drift under 3e-3 (measured 9e-4), L1 of rho under 6e-2 (measured
# 4.5e-2, the contact dominating).
accuracy_run(hard.strong_shock hard_strong_shock_bgrid "steps = 40, guard = 0.01")
accuracy_check(hard.strong_shock.stable hard.strong_shock
  ${check} --momentum 1e-8 --energy-drift 3e-3 ${hard_work}/hard.strong_shock)
accuracy_check(accuracy.strong_shock_l1 hard.strong_shock
  $<TARGET_FILE:accuracy_tube_error> --case strong --time 0.2 --dt 0.005 --max rho=0.06,p=0.02
  ${hard_work}/hard.strong_shock)

# Toro's 123: two rarefactions and a near vacuum (rho* = 0.022).
accuracy_run(hard.double_rarefaction hard_double_rarefaction_bgrid "steps = 40, guard = 0.01")
accuracy_check(hard.double_rarefaction.stable hard.double_rarefaction
  ${check} --momentum 1e-8 --energy-drift 1e-3 ${hard_work}/hard.double_rarefaction)
accuracy_check(accuracy.double_rarefaction_l1 hard.double_rarefaction
  $<TARGET_FILE:accuracy_tube_error> --case 123 --time 0.2 --dt 0.005 --max rho=0.005,p=0.0025
  ${hard_work}/hard.double_rarefaction)

# Coincident and nearly coincident particles (a particle halved into two at the same place or
# 1e-8 h apart) through whole runs: stable, the book's particles as in the book to the files'
# last digits (measured: 8e-10 in the tube, 1e-8 in the cavity, of the largest value), and
# bgrid's pairs those of direct_find (the files are identical).
accuracy_run(hard.coincident_tube hard_coincident_tube_bgrid "steps = 40, guard = 0.01")
accuracy_run(hard.coincident_tube_direct hard_coincident_tube_direct "steps = 40")
accuracy_check(hard.coincident_tube.stable "hard.coincident_tube;hard.book_tube"
  ${check} --momentum 1e-8 --energy-drift 1e-3 --first 400 --like ${hard_work}/hard.book_tube 1e-8
  ${hard_work}/hard.coincident_tube)
accuracy_same_files(hard.coincident_tube.bgrid_equals_direct hard.coincident_tube
  hard.coincident_tube_direct "hard.coincident_tube;hard.coincident_tube_direct")
accuracy_run(hard.coincident_cavity hard_coincident_cavity_bgrid "steps = 200, guard = 0.01")
accuracy_run(hard.coincident_cavity_direct hard_coincident_cavity_direct "steps = 200")
accuracy_check(hard.coincident_cavity.stable "hard.coincident_cavity;hard.book_cavity"
  ${check} --energy-drift 1e-3 --box 0 1e-3 --box-y 0 1e-3 --first 1600
  --like ${hard_work}/hard.book_cavity 1e-7 ${hard_work}/hard.coincident_cavity)
accuracy_same_files(hard.coincident_cavity.bgrid_equals_direct hard.coincident_cavity
  hard.coincident_cavity_direct "hard.coincident_cavity;hard.coincident_cavity_direct")

# Particles far outside the domain (up to 1e6 away): the book's particles move bit for bit as in
# the book, with bgrid and with direct_find.
accuracy_run(hard.far_tube hard_far_tube_bgrid "steps = 40, guard = 0.01")
accuracy_run(hard.far_tube_direct hard_far_tube_direct "steps = 40")
accuracy_check(hard.far_tube.stable "hard.far_tube;hard.book_tube"
  ${check} --momentum 1e-8 --energy-drift 1e-3 --first 400 --like ${hard_work}/hard.book_tube 0
  ${hard_work}/hard.far_tube)
accuracy_same_files(hard.far_tube.bgrid_equals_direct hard.far_tube hard.far_tube_direct
  "hard.far_tube;hard.far_tube_direct")
accuracy_run(hard.far_cavity hard_far_cavity_bgrid "steps = 200, guard = 0.01")
accuracy_check(hard.far_cavity.stable "hard.far_cavity;hard.book_cavity"
  ${check} --energy-drift 1e-3 --first 1600 --box 0 1e-3 --box-y 0 1e-3
  --like ${hard_work}/hard.book_cavity 0 ${hard_work}/hard.far_cavity)

# The book cavity for 10,000 steps (t = 0.5 s): no particle outside the box at any save, and
# none faster than the lid (1e-3 m/s) from t = 0.1 s on (saves every 0.05 s from step 2000). The
# impulsive start overshoots the lid speed by a few per cent near the lid for a while (1.075e-3
# at step 500), so the speed bound starts after the start-up.
accuracy_run(hard.cavity_long shear_cavity_bgrid
  "steps = 10000, guard = 0.01, save_step = 1000, series = .true., series_from = 2000" TIMEOUT 120)
accuracy_check(hard.cavity_long.stable hard.cavity_long
  ${check} --all-saves --energy-drift 1e-2 --max-speed 1e-3 --box 0 1e-3 --box-y 0 1e-3
  ${hard_work}/hard.cavity_long)

# A time step just above the stable limit (the book tube at dt = 0.006, limit about 0.00595): the
# guard stops the run with its message, and no file it wrote holds a NaN or an Inf (every step
# is saved). Without the guard the same run blows up; at the book's dt the guard lets the run
# through and changes no byte.
accuracy_run(hard.dt_above_limit shock_tube_bgrid
  "dt = 0.006, steps = 200, guard = 0.01, save_step = 1, series = .true."
  EXPECT "stability guard: step [0-9]+ .*above the stable limit")
accuracy_check(hard.dt_above_limit.no_nan_written hard.dt_above_limit
  ${check} --all-saves ${hard_work}/hard.dt_above_limit)
accuracy_run(hard.dt_above_limit_unguarded shock_tube_bgrid "dt = 0.006, steps = 200")
accuracy_check(hard.dt_above_limit_unguarded.blows_up hard.dt_above_limit_unguarded
  ${check} --energy-drift 1 ${hard_work}/hard.dt_above_limit_unguarded)
set_tests_properties(hard.dt_above_limit_unguarded.blows_up PROPERTIES WILL_FAIL TRUE)
accuracy_run(hard.dt_stable_guarded shock_tube_bgrid "steps = 40, guard = 0.01")
accuracy_same_files(hard.dt_stable_guarded.same_as_book hard.dt_stable_guarded hard.book_tube
  "hard.dt_stable_guarded;hard.book_tube")

# VTK XML output: the book cavity saved at steps 250 and 500, 1600 real and 320 virtual particles.
accuracy_run(accuracy.vtk shear_cavity_bgrid "steps = 500, save_step = 250, vtk = .true.")
accuracy_check(accuracy.vtk.valid accuracy.vtk
  sh ${CMAKE_CURRENT_SOURCE_DIR}/hard/vtk_check.sh ${hard_work}/accuracy.vtk 1920 2)
set_tests_properties(accuracy.vtk.valid PROPERTIES SKIP_RETURN_CODE 77)

# The speed guard (speed_guard = 10: no particle faster than 10 times the lid) sees a cavity blow-up
# coming before the energy guard does. The 80 x 80 cavity of the study (refine, dt = 1.25e-5) with
# both guards on: the speed guard stops it (measured: step 7,091, t = 0.089 s, about 35 s), so the
# energy guard, which alone stops it at step 12,275, has not fired by then.
accuracy_run(hard.cavity_80_speed_guard accuracy_cavity_bgrid
  "n = 80, refine = .true., steps = 40000, print_step = 1000000, save_step = 1000000, guard = 0.01, speed_guard = 10.0"
  EXPECT "speed guard: step [0-9]+ .*particle [0-9]+ has the speed .* times the reference speed"
  TIMEOUT 180)
# The same on a short case: the book cavity (40 x 40) at a time step 3 times the
# book's, above its stable limit: the speed guard stops it with its message (measured: step 8),
# at an earlier step than the energy guard stops the same run (step 31), and no file it saved
# (every step is saved) holds a NaN or an Inf. At the book's dt the speed guard lets the run
# through and changes no byte.
set(fast_cavity "dt = 1.5e-4, steps = 200, save_step = 1")
accuracy_run(hard.cavity_speed_guard shear_cavity_bgrid
  "${fast_cavity}, guard = 0.01, speed_guard = 10.0"
  EXPECT "speed guard: step [0-9]+ .*particle [0-9]+ has the speed .* times the reference speed")
accuracy_run(hard.cavity_energy_guard shear_cavity_bgrid "${fast_cavity}, guard = 0.01"
  EXPECT "stability guard: step [0-9]+ .*above the stable limit")
accuracy_check(hard.cavity_speed_guard.earlier "hard.cavity_speed_guard;hard.cavity_energy_guard"
  sh ${CMAKE_CURRENT_SOURCE_DIR}/hard/earlier.sh ${hard_work}/hard.cavity_speed_guard
  ${hard_work}/hard.cavity_energy_guard)
accuracy_check(hard.cavity_speed_guard.no_nan_written hard.cavity_speed_guard
  ${check} ${hard_work}/hard.cavity_speed_guard)
accuracy_run(hard.cavity_speed_guarded shear_cavity_bgrid "steps = 200, speed_guard = 10.0")
accuracy_same_files(hard.cavity_speed_guarded.same_as_book hard.cavity_speed_guarded
  hard.book_cavity "hard.cavity_speed_guarded;hard.book_cavity")
# The speed guard needs a reference speed: the book tube starts at rest between fixed ends, so it
# stops with a message instead of running unguarded; bad values of the new keys are refused.
accuracy_run(hard.speed_guard_no_reference shock_tube_bgrid "steps = 5, speed_guard = 10.0"
  EXPECT "speed guard: no reference speed")
accuracy_run(hard.speed_guard_negative shear_cavity_bgrid "steps = 5, speed_guard = -1.0"
  EXPECT "speed_guard must not be negative")
accuracy_run(hard.sound_scale_zero shear_cavity_bgrid "steps = 5, sound_scale = 0.0"
  EXPECT "sound_scale must be positive")
# sound_scale = 1 is the book's cavity byte for byte; 2 changes it.
accuracy_run(hard.sound_scale_one shear_cavity_bgrid "steps = 200, sound_scale = 1.0")
accuracy_same_files(hard.sound_scale_one.same_as_book hard.sound_scale_one hard.book_cavity
  "hard.sound_scale_one;hard.book_cavity")
accuracy_run(hard.sound_scale_two shear_cavity_bgrid "steps = 200, sound_scale = 2.0")
accuracy_same_files(hard.sound_scale_two.differs hard.sound_scale_two hard.book_cavity
  "hard.sound_scale_two;hard.book_cavity")
set_tests_properties(hard.sound_scale_two.differs PROPERTIES WILL_FAIL TRUE)
# h_factor (h in left spacings of the tube): 8 is the book's h byte for byte; 4 (at half the
# book's dt, which is above the limit for that h) changes the run and is nearer the exact solution
# at N = 400 than the book's h (measured L1 rho 6.77e-3, p 7.08e-3, v 1.00e-2, e 1.71e-2; the
# bounds are 15 % above);
# zero, negative, not a number, a kernel wider than the tube, the cavity and a hard case are refused.
accuracy_run(hard.h_factor_eight shock_tube_bgrid "steps = 40, h_factor = 8.0")
accuracy_same_files(hard.h_factor_eight.same_as_book hard.h_factor_eight hard.book_tube
  "hard.h_factor_eight;hard.book_tube")
accuracy_run(hard.h_factor_four shock_tube_bgrid "steps = 80, dt = 0.0025, h_factor = 4.0")
accuracy_same_files(hard.h_factor_four.differs hard.h_factor_four hard.book_tube
  "hard.h_factor_four;hard.book_tube")
set_tests_properties(hard.h_factor_four.differs PROPERTIES WILL_FAIL TRUE)
accuracy_check(hard.h_factor_four.l1 hard.h_factor_four
  $<TARGET_FILE:accuracy_tube_error> --time 0.2 --dt 0.0025 --max rho=0.0078,p=0.0082,v=0.0115,e=0.0197
  ${hard_work}/hard.h_factor_four)
accuracy_run(hard.h_factor_zero shock_tube_bgrid "steps = 5, h_factor = 0.0"
  EXPECT "h_factor must be positive")
accuracy_run(hard.h_factor_negative shock_tube_bgrid "steps = 5, h_factor = -2.0"
  EXPECT "h_factor must be positive")
accuracy_run(hard.h_factor_nan shock_tube_bgrid "steps = 5, h_factor = NaN"
  EXPECT "h_factor must be positive")
accuracy_run(hard.h_factor_too_large shock_tube_bgrid "steps = 5, h_factor = 321.0"
  EXPECT "h_factor is too large for n = 400: h would exceed half the tube .at most 320.0 left spacings")
accuracy_run(hard.h_factor_cavity shear_cavity_bgrid "steps = 5, h_factor = 2.0"
  EXPECT "h_factor is a key of the shock tube")
accuracy_run(hard.h_factor_hard_case hard_strong_shock_bgrid "steps = 5, h_factor = 8.0"
  EXPECT "h_factor applies to the book tube")

# The cavity that converges (scene shear_cavity_converging: the book's without XSPH;
# study/cavity_converging.sh) at 20 x 20 and 30 x 30 to t = 0.5 s with the study's dt and saves
# (dt = 2.5e-5 (40/n)^2, 11 saves from t = 0.3 s), both guards on: finite, in the box, no particle
# faster than the lid at the saves; its centreline L1 against the reference flow within bounds
# about 15 % above the measured 7.67e-2 (20) and 5.75e-2 (30); and falling from 20 to 30 (measured
# ratio 0.75; the bound 0.92 fails a scheme that does not refine, as the book's, whose L1 goes from
# 6.15e-2 to 5.93e-2, a ratio of 0.96). About 1 and 4 s.
set(cavity_l1_sh sh ${CMAKE_CURRENT_SOURCE_DIR}/hard/cavity_l1.sh
  $<TARGET_FILE:accuracy_cavity_error> ${CMAKE_CURRENT_SOURCE_DIR}/results/cavity_reference.dat)
accuracy_run(hard.cavity_converging_20 accuracy_cavity_conv_bgrid
  "n = 20, refine = .true., dt = 0.0001, steps = 5000, print_step = 1000000, save_step = 200, series = .true., series_from = 3000, guard = 0.01, speed_guard = 10.0"
  TIMEOUT 120)
accuracy_run(hard.cavity_converging_30 accuracy_cavity_conv_bgrid
  "n = 30, refine = .true., dt = 4.4444444444444447e-05, steps = 11250, print_step = 1000000, save_step = 450, series = .true., series_from = 6750, guard = 0.01, speed_guard = 10.0"
  TIMEOUT 180)
foreach(n 20 30)
  accuracy_check(hard.cavity_converging_${n}.stable hard.cavity_converging_${n}
    ${check} --all-saves --energy-drift 1e-2 --max-speed 1e-3 --box 0 1e-3 --box-y 0 1e-3
    ${hard_work}/hard.cavity_converging_${n})
endforeach()
accuracy_check(accuracy.cavity_converging_l1_20 hard.cavity_converging_20
  ${cavity_l1_sh} max 8.8e-2 ${hard_work}/hard.cavity_converging_20)
accuracy_check(accuracy.cavity_converging_l1_30 hard.cavity_converging_30
  ${cavity_l1_sh} max 6.6e-2 ${hard_work}/hard.cavity_converging_30)
accuracy_check(accuracy.cavity_converging_l1_falls
  "hard.cavity_converging_20;hard.cavity_converging_30"
  ${cavity_l1_sh} falls 0.92 ${hard_work}/hard.cavity_converging_20
  ${hard_work}/hard.cavity_converging_30)
