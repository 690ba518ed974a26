# The drop-in proven on the legacy drivers: legacy_sph built with fortran/dropin/ in place of its
# direct_find.f and link_list.f writes the same output files, byte for byte, as with its own
# direct_find; the own-kernel variant too; the drop-in link_list gives direct_find's answers and
# agrees with the legacy link_list to round-off with identical pair sets; the legacy messages
# and stops are kept. Every test is named dropin.*.

set(golden ${LEGACY_GOLDEN_DIR})
set(book_files ${LEGACY_BOOK_FILES})
set(vp_files ${LEGACY_VP_FILES})
set(state_files f_xv.dat f_state.dat f_other.dat)
set(dropin ${BGRID_DROPIN_DIR})
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)

# Test-only variants (shock_tube_bgrid and shear_cavity_bgrid are built in legacy_sph/).
foreach(scene shock_tube shear_cavity)
  legacy_sph_bgrid_program(${scene}_bgrid_own_kernel SCENE ${scene} NNPS 1 OWN_KERNEL)
  legacy_sph_bgrid_program(${scene}_bgrid_linklist SCENE ${scene} NNPS 2)
  legacy_sph_bgrid_program(${scene}_bgrid_own_kernel_linklist SCENE ${scene} NNPS 2 OWN_KERNEL)
endforeach()

# dropin_case(<name> ...): legacy_case with the dropin prefix.
function(dropin_case name)
  legacy_case(${name} PREFIX dropin ${ARGN})
endfunction()

# dropin_reference(<name> <fixture> ...): a run whose files later tests compare with.
function(dropin_reference name fixture)
  dropin_case(${name} ${ARGN})
  set_tests_properties(dropin.${name} PROPERTIES FIXTURES_SETUP ${fixture})
endfunction()
function(dropin_requires name fixture)
  set_tests_properties(dropin.${name} PROPERTIES FIXTURES_REQUIRED ${fixture})
endfunction()

set(table_regex "time: neighbour_search +[0-9]+\\.[0-9]+ s" "time: total +[0-9.]+ s")

# ---- Book runs: byte-identical with the legacy direct_find (the golden files) -----------------
foreach(variant bgrid bgrid_own_kernel)
  dropin_case(shock_tube.${variant}.book PROGRAM shock_tube_${variant} INPUT 40 0
    EXPECT_REGEX "search: direct_find" ${table_regex}
    FILES ${book_files} SAME_AS ${golden}/shock_tube)
  dropin_case(shear_cavity.${variant}.book PROGRAM shear_cavity_${variant} INPUT 500 0
    EXPECT_REGEX "search: direct_find" ${table_regex} ${LEGACY_CAVITY_STEP100_REGEX}
    FILES ${book_files} ${vp_files} SAME_AS ${golden}/shear_cavity)
endforeach()

# ---- Scaled runs: 10,000 shock-tube particles, 200 x 200 cavity particles ----------------------
set(tube_nml "&run n = 10000, dt = 0.00015, steps = 5, save_step = 5 /")
set(cavity_nml "&run n = 200, steps = 3, save_step = 3 /")
dropin_reference(shock_tube.direct.scaled scaled_tube PROGRAM shock_tube_direct
  NAMELIST ${tube_nml} EXPECT_REGEX "Total number of particles +10000" TIMEOUT 300
  FILES ${state_files})
dropin_reference(shear_cavity.direct.scaled scaled_cavity PROGRAM shear_cavity_direct
  NAMELIST ${cavity_nml} EXPECT_REGEX "Total number of particles +40000" TIMEOUT 600
  FILES ${state_files} ${vp_files})
foreach(variant bgrid bgrid_own_kernel)
  dropin_case(shock_tube.${variant}.scaled PROGRAM shock_tube_${variant} NAMELIST ${tube_nml}
    FILES ${state_files} SAME_AS ${work}/shock_tube.direct.scaled/data)
  dropin_requires(shock_tube.${variant}.scaled scaled_tube)
  dropin_case(shear_cavity.${variant}.scaled PROGRAM shear_cavity_${variant}
    NAMELIST ${cavity_nml} FILES ${state_files} ${vp_files}
    SAME_AS ${work}/shear_cavity.direct.scaled/data)
  dropin_requires(shear_cavity.${variant}.scaled scaled_cavity)
endforeach()

# ---- link_list: the drop-in gives direct_find's answers (canonical order, uniform h), and
# agrees with the legacy link_list to round-off ---------------------------------------------------
dropin_reference(shock_tube.legacy_linklist.book linklist_tube PROGRAM shock_tube_linklist
  INPUT 40 0 FILES ${state_files})
dropin_reference(shear_cavity.legacy_linklist.book linklist_cavity PROGRAM shear_cavity_linklist
  INPUT 500 0 FILES ${state_files})
foreach(variant bgrid_linklist bgrid_own_kernel_linklist)
  dropin_case(shock_tube.${variant}.book PROGRAM shock_tube_${variant} INPUT 40 0
    EXPECT_REGEX "search: link_list" FILES ${book_files} SAME_AS ${golden}/shock_tube)
  dropin_case(shear_cavity.${variant}.book PROGRAM shear_cavity_${variant} INPUT 500 0
    EXPECT_REGEX "search: link_list" ${LEGACY_CAVITY_STEP100_REGEX}
    FILES ${book_files} ${vp_files} SAME_AS ${golden}/shear_cavity)
endforeach()
dropin_case(shock_tube.bgrid_linklist.close_to_legacy_linklist PROGRAM shock_tube_bgrid_linklist
  INPUT 40 0 FILES ${state_files} CLOSE_TO ${work}/shock_tube.legacy_linklist.book/data
  RTOL 1e-6 ATOL 1e-12)
dropin_requires(shock_tube.bgrid_linklist.close_to_legacy_linklist linklist_tube)
dropin_case(shear_cavity.bgrid_linklist.close_to_legacy_linklist
  PROGRAM shear_cavity_bgrid_linklist INPUT 500 0 FILES ${state_files}
  CLOSE_TO ${work}/shear_cavity.legacy_linklist.book/data RTOL 1e-6 ATOL 1e-15)
dropin_requires(shear_cavity.bgrid_linklist.close_to_legacy_linklist linklist_cavity)

# Pair sets at every step, on the same coordinates (tests/legacy/pair_agreement.f compares the
# direct_find and link_list it is linked with): the drop-in direct_find against the legacy
# link_list along the legacy link_list's run, and the legacy direct_find against the drop-in
# link_list along the drop-in's run.
foreach(scene shock_tube shear_cavity)
  legacy_sph_add_library(dropin_${scene}_bgrid_direct SCENE ${scene} NNPS 2
    REPLACE direct_find.f ${dropin}/direct_find.f SOURCES ${dropin}/bgrid_dropin.f
    LINK bgrid_dropin)
  legacy_sph_add_library(dropin_${scene}_bgrid_linklist SCENE ${scene} NNPS 2
    REPLACE link_list.f ${dropin}/link_list.f SOURCES ${dropin}/bgrid_dropin.f
    LINK bgrid_dropin)
  foreach(lib bgrid_direct bgrid_linklist)
    add_executable(dropin_pairs_${scene}_${lib} ${LEGACY_SPH_DIR}/../tests/legacy/pair_agreement.f)
    target_link_libraries(dropin_pairs_${scene}_${lib}
      PRIVATE dropin_${scene}_${lib} bgrid_exact_fp bgrid_warnings)
    set_target_properties(dropin_pairs_${scene}_${lib} PROPERTIES LINKER_LANGUAGE CXX)
  endforeach()
endforeach()
foreach(lib bgrid_direct bgrid_linklist)
  dropin_case(pairs.shock_tube.${lib} PROGRAM dropin_pairs_shock_tube_${lib}
    NAMELIST "&run steps = 40, output_dir = '@WORKDIR@' /" OUTDIR @WORKDIR@
    EXPECT_REGEX "step 1: 4935 pairs" "pair sets agree at all 41 searches")
  dropin_case(pairs.shear_cavity.${lib} PROGRAM dropin_pairs_shear_cavity_${lib}
    NAMELIST "&run steps = 500, output_dir = '@WORKDIR@' /" OUTDIR @WORKDIR@
    EXPECT_REGEX "step 1: 9026 pairs" "step 100: 12094 pairs" "pair sets agree at all 501 searches")
endforeach()

# ---- Screen output: the statistics blocks, the step headers, the monitored particle ----------
# The drop-in prints what the legacy direct_find prints, line for line (the clock aside): the book
# cavity (statistics at steps 100 to 500) and scaled runs whose searches print at step 100 and 200.
set(screen_tube_nml "&run n = 1000, dt = 0.00015, steps = 200 /")
set(screen_cavity_nml "&run n = 60, steps = 200 /")
dropin_reference(shear_cavity.direct.book_screen screen_cavity_book PROGRAM shear_cavity_direct
  INPUT 500 0 EXPECT_REGEX "Total pairs : +12094")
dropin_reference(shock_tube.direct.scaled_screen screen_tube PROGRAM shock_tube_direct
  NAMELIST ${screen_tube_nml} EXPECT_REGEX "Total pairs :")
dropin_reference(shear_cavity.direct.scaled_screen screen_cavity PROGRAM shear_cavity_direct
  NAMELIST ${screen_cavity_nml} EXPECT_REGEX "Total pairs :")
foreach(variant bgrid bgrid_own_kernel)
  dropin_case(shear_cavity.${variant}.book_screen PROGRAM shear_cavity_${variant} INPUT 500 0
    SAME_SCREEN_AS ${work}/shear_cavity.direct.book_screen)
  dropin_requires(shear_cavity.${variant}.book_screen screen_cavity_book)
  dropin_case(shock_tube.${variant}.scaled_screen PROGRAM shock_tube_${variant}
    NAMELIST ${screen_tube_nml} SAME_SCREEN_AS ${work}/shock_tube.direct.scaled_screen)
  dropin_requires(shock_tube.${variant}.scaled_screen screen_tube)
  dropin_case(shear_cavity.${variant}.scaled_screen PROGRAM shear_cavity_${variant}
    NAMELIST ${screen_cavity_nml} SAME_SCREEN_AS ${work}/shear_cavity.direct.scaled_screen)
  dropin_requires(shear_cavity.${variant}.scaled_screen screen_cavity)
endforeach()

# ---- Divisions from the environment: any value gives the same files ---------------------------
dropin_case(shock_tube.bgrid.divisions_env PROGRAM shock_tube_bgrid INPUT 40 0
  ENVIRONMENT BGRID_DIVISIONS=3 FILES ${book_files} SAME_AS ${golden}/shock_tube)
dropin_case(shear_cavity.bgrid.divisions_env PROGRAM shear_cavity_bgrid INPUT 500 0
  ENVIRONMENT BGRID_DIVISIONS=7,1000 FILES ${book_files} ${vp_files}
  SAME_AS ${golden}/shear_cavity)
dropin_case(shock_tube.bgrid.divisions_env_invalid PROGRAM shock_tube_bgrid INPUT 40 0
  ENVIRONMENT BGRID_DIVISIONS=many
  EXPECT_REGEX " >>> ERROR <<< : bgrid: BGRID_DIVISIONS = many is not a list of integers\n")

# ---- The pair order from the environment -----------------------------------------------------
# BGRID_ORDER=canonical and an empty value keep direct_find's order, so the files stay the golden
# ones byte for byte (unset: the book runs above). BGRID_ORDER=any gives the same pairs with the
# same w and dwdx in another order, so only the sums over the pairs (density, forces, energy)
# round differently, by an ulp or so per sum and step. The files print 8 digits; the tolerance
# is the one the legacy link_list's runs, which also sum in another order, meet against the same
# files: RTOL 1e-6 for the values the physics sets, ATOL for those that are round-off themselves
# (the velocities of the gas ahead of the waves, 1e-7 to 1e-16). With a test build of the
# library whose any order shuffled the pairs at random, the tube at N = 6400 after 640 steps
# (tests/accuracy/study/order_any_tube.sh) needed ATOL 1.7e-13, and the files of the book tube
# and the book cavity stayed equal. An any order that is the canonical one passes too.
foreach(value canonical "")
  if(value STREQUAL "")
    set(tag empty)
  else()
    set(tag ${value})
  endif()
  dropin_case(shock_tube.bgrid.order_${tag} PROGRAM shock_tube_bgrid INPUT 40 0
    ENVIRONMENT "BGRID_ORDER=${value}" EXPECT_REGEX "search: direct_find" ${table_regex}
    FILES ${book_files} SAME_AS ${golden}/shock_tube)
endforeach()
foreach(variant bgrid bgrid_own_kernel bgrid_linklist)
  dropin_case(shock_tube.${variant}.order_any PROGRAM shock_tube_${variant} INPUT 40 0
    ENVIRONMENT BGRID_ORDER=any EXPECT_REGEX ${table_regex}
    FILES ${book_files} CLOSE_TO ${golden}/shock_tube RTOL 1e-6 ATOL 1e-12)
endforeach()
dropin_case(shear_cavity.bgrid.order_any PROGRAM shear_cavity_bgrid INPUT 500 0
  ENVIRONMENT BGRID_ORDER=any EXPECT_REGEX ${table_regex} "Total pairs : +12094"
  FILES ${book_files} ${vp_files} CLOSE_TO ${golden}/shear_cavity RTOL 1e-6 ATOL 1e-15)
# Another value stops at the first search, before the first time step, with the drop-in's
# message naming the variable and the values it takes (a plain stop, as the drop-in's other
# errors and the legacy routines stop).
foreach(value bogus ANY "any,canonical")
  string(MAKE_C_IDENTIFIER "${value}" tag)
  dropin_case(shock_tube.bgrid.order_invalid_${tag} PROGRAM shock_tube_bgrid INPUT 40 0
    ENVIRONMENT "BGRID_ORDER=${value}"
    EXPECT_REGEX " >>> ERROR <<< : bgrid: BGRID_ORDER = ${value} is not canonical or any\n$"
    REJECT_REGEX "Are you going to run more")
endforeach()

# ---- The legacy overflow messages and stop ------------------------------------------------------
legacy_sph_add_program(dropin_shock_tube_direct_small SCENE shock_tube NNPS 1
  PARAMS max_interaction=1000)
legacy_sph_bgrid_program(dropin_shock_tube_bgrid_small SCENE shock_tube NNPS 1
  PARAMS max_interaction=1000)
legacy_sph_bgrid_program(dropin_shock_tube_bgrid_linklist_small SCENE shock_tube NNPS 2
  PARAMS max_interaction=1000)
foreach(p direct_small bgrid_small)
  dropin_case(shock_tube.${p}.overflow PROGRAM dropin_shock_tube_${p} INPUT 40 0
    EXPECT_REGEX " >>> ERROR <<< : Too many interactions\n$")
endforeach()
dropin_case(shock_tube.bgrid_linklist_small.overflow PROGRAM dropin_shock_tube_bgrid_linklist_small
  INPUT 40 0 EXPECT_REGEX " >>> Error <<< : too many interactions\n$")

# ---- Bad coordinates and smoothing lengths: the library's message names the particle -----------
set(bad_inc ${CMAKE_CURRENT_BINARY_DIR}/bad_input_include)
configure_file(bad_input_param.inc ${bad_inc}/param.inc COPYONLY)
add_executable(dropin_bad_input bad_input.f ${dropin}/direct_find.f ${dropin}/link_list.f
                                ${dropin}/bgrid_dropin.f)
target_include_directories(dropin_bad_input PRIVATE ${bad_inc})
target_link_libraries(dropin_bad_input PRIVATE bgrid_dropin bgrid_warnings)
set_target_properties(dropin_bad_input PROPERTIES LINKER_LANGUAGE CXX)
dropin_case(bad_input.nan_coordinate PROGRAM dropin_bad_input ARGS nan
  EXPECT_REGEX " >>> ERROR <<< : bgrid: particle 3: x\\(2\\) is NaN\n")
dropin_case(bad_input.inf_coordinate PROGRAM dropin_bad_input ARGS inf
  EXPECT_REGEX " >>> ERROR <<< : bgrid: particle 3: x\\(2\\) is [+]?Inf")
dropin_case(bad_input.negative_h PROGRAM dropin_bad_input ARGS negative_h
  EXPECT_REGEX " >>> ERROR <<< : bgrid: particle 4: h = -0.1 is not positive\n")
dropin_case(bad_input.zero_h_link_list PROGRAM dropin_bad_input ARGS zero_h_link_list
  EXPECT_REGEX " >>> ERROR <<< : bgrid: h \\(one for all particles\\) = 0 is not positive\n")
# Five points 0.1 apart with h = 0.1: the four neighbours, and (3, 5), whose computed distance
# 0.5 - 0.30000000000000004 is just under 2h; (2, 4) sits exactly at 2h and is out.
dropin_case(bad_input.valid_input PROGRAM dropin_bad_input ARGS valid
  EXPECT_REGEX "^ pairs: 5\n")

# ---- The own-kernel variant really uses the program's kernel ----------------------------------
# With a modified kernel routine (tent_kernel.f), the own-kernel drop-in writes exactly what the
# legacy direct_find writes, while the default drop-in (the library's legacy kernel) does not.
legacy_sph_add_program(dropin_shock_tube_tent_direct SCENE shock_tube NNPS 1
  REPLACE kernel.f tent_kernel.f)
legacy_sph_bgrid_program(dropin_shock_tube_tent_own_kernel SCENE shock_tube NNPS 1 OWN_KERNEL
  REPLACE kernel.f tent_kernel.f)
legacy_sph_bgrid_program(dropin_shock_tube_tent_library_kernel SCENE shock_tube NNPS 1
  REPLACE kernel.f tent_kernel.f)
dropin_reference(shock_tube.tent_kernel.direct tent_tube PROGRAM dropin_shock_tube_tent_direct
  INPUT 40 0 FILES ${state_files} DIFFER_FROM ${golden}/shock_tube)
dropin_case(shock_tube.tent_kernel.own_kernel_same_as_direct
  PROGRAM dropin_shock_tube_tent_own_kernel INPUT 40 0
  FILES ${state_files} SAME_AS ${work}/shock_tube.tent_kernel.direct/data)
dropin_requires(shock_tube.tent_kernel.own_kernel_same_as_direct tent_tube)
dropin_case(shock_tube.tent_kernel.library_kernel_differs
  PROGRAM dropin_shock_tube_tent_library_kernel INPUT 40 0
  FILES f_state.dat DIFFER_FROM ${work}/shock_tube.tent_kernel.direct/data)
dropin_requires(shock_tube.tent_kernel.library_kernel_differs tent_tube)
