# The Fortran code with a second compiler, flang-new 16 (Debian package flang-16): a second build
# tree with flang as the Fortran compiler (C++ stays the first tree's) builds legacy_sph's shock
# tube and cavity with their own direct_find and with bgrid's drop-in; the book runs of both must
# write byte-identical files. The module bgrid, the comparison with gfortran's golden files and an
# install with a flang consumer come after. Every test is named flang.*.
#
# tests/setup.sh installs flang-16, so a missing flang-new is a failure, not a skip: the test
# flang.compiler is registered in its place and fails with the package to install (as the leak
# test does without valgrind).
find_program(BGRID_FLANG NAMES flang-new-16 flang-new)
if(NOT BGRID_FLANG)
  message(WARNING "flang-new-16 (Debian package flang-16) not found: the flang tests will fail")
  add_test(NAME flang.compiler
    COMMAND ${CMAKE_COMMAND} -E echo "flang-new-16 not found: apt-get install -y flang-16")
  set_tests_properties(flang.compiler PROPERTIES FAIL_REGULAR_EXPRESSION "not found")
  return()
endif()

set(tree ${CMAKE_CURRENT_BINARY_DIR}/build)
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(run_case ${PROJECT_SOURCE_DIR}/tests/legacy/run_case.cmake)
set(golden ${PROJECT_SOURCE_DIR}/tests/legacy/golden)
set(book_files ini_xv.dat ini_state.dat ini_other.dat f_xv.dat f_state.dat f_other.dat)
set(vp_files xv_vp.dat state_vp.dat other_vp.dat)
set(programs shock_tube_direct shock_tube_bgrid shear_cavity_direct shear_cavity_bgrid)
# File lists for the scripts, comma-separated (a ';' would split the command's argument).
string(REPLACE ";" "," tube_list "${book_files}")
string(REPLACE ";" "," cavity_list "${book_files};${vp_files}")

# ---- The flang tree: the four programs, and the shared core library for the install ----------
set(targets ${programs} bgrid_shared)
string(REPLACE ";" "," targets "${targets}")
add_test(NAME flang.build
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${tree}
          -DFLANG=${BGRID_FLANG} -DCXX=${CMAKE_CXX_COMPILER}
          -DCXX_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -DTARGETS=${targets}
          -DGENERATOR=${CMAKE_GENERATOR} -P ${CMAKE_CURRENT_SOURCE_DIR}/flang_build.cmake)
# A build of its own, like native.cpp_suites: started early, so that the others run beside it.
set_tests_properties(flang.build PROPERTIES TIMEOUT 1800 COST 9000 FIXTURES_SETUP flang_tree)

# ---- Book runs: the drop-in's files equal direct_find's, byte for byte, under flang -----------
# flang_run(<scene> <search> <steps> <files> [SAME_AS <dir>]): the test flang.<scene>.<search>,
# the book run of <scene>_<search> from the flang tree (run_case.cmake of tests/legacy).
function(flang_run scene search steps files)
  cmake_parse_arguments(PARSE_ARGV 4 a "" "SAME_AS" "")
  set(name ${scene}.${search})
  set(case ${CMAKE_CURRENT_BINARY_DIR}/cases/${name}.cmake)
  set(text "set(PROGRAM ${tree}/legacy_sph/${scene}_${search})\n")
  string(APPEND text "set(WORKDIR ${work}/${name})\n")
  string(APPEND text "set(INPUT ${steps} 0)\n")
  string(APPEND text "set(EXPECT_REGEX \"search: direct_find\")\n")
  string(APPEND text "set(FILES ${files})\n")
  if(a_SAME_AS)
    string(APPEND text "set(SAME_AS ${a_SAME_AS})\n")
  endif()
  file(WRITE ${case} "${text}")
  add_test(NAME flang.${name} COMMAND ${CMAKE_COMMAND} -DCASE=${case} -P ${run_case})
  set_tests_properties(flang.${name} PROPERTIES FIXTURES_REQUIRED flang_tree TIMEOUT 600)
endfunction()

flang_run(shock_tube direct 40 "${book_files}")
flang_run(shock_tube bgrid 40 "${book_files}" SAME_AS ${work}/shock_tube.direct/data)
flang_run(shear_cavity direct 500 "${book_files};${vp_files}")
flang_run(shear_cavity bgrid 500 "${book_files};${vp_files}"
  SAME_AS ${work}/shear_cavity.direct/data)
foreach(scene shock_tube shear_cavity)
  set_tests_properties(flang.${scene}.direct PROPERTIES FIXTURES_SETUP flang_${scene})
  set_tests_properties(flang.${scene}.bgrid PROPERTIES
    FIXTURES_REQUIRED "flang_tree;flang_${scene}")
endforeach()

# ---- flang against gfortran: how many of the runs' files equal the golden files (reported) ----
add_test(NAME flang.golden_report
  COMMAND ${CMAKE_COMMAND} -DWORK=${work} -DGOLDEN=${golden}
          -DTUBE_FILES=${tube_list} -DCAVITY_FILES=${cavity_list}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_report.cmake)
set_tests_properties(flang.golden_report PROPERTIES
  FIXTURES_REQUIRED "flang_shock_tube;flang_shear_cavity")

# ---- Module bgrid under flang: its tests where flang can build it ----------------------------
add_test(NAME flang.fortran_module
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DFLANG_TREE=${tree}
          -DBUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}/module_build -DFLANG=${BGRID_FLANG}
          -DCXX=${CMAKE_CXX_COMPILER} -DGENERATOR=${CMAKE_GENERATOR} -DCTEST=${CMAKE_CTEST_COMMAND}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/fortran_module.cmake)
set_tests_properties(flang.fortran_module PROPERTIES FIXTURES_REQUIRED flang_tree TIMEOUT 1500)

# ---- The flang tree installed, and a flang program that finds it with find_package ------------
add_test(NAME flang.install_consumer
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DFLANG_TREE=${tree}
          -DWORK=${work}/install_consumer -DFLANG=${BGRID_FLANG} -DGENERATOR=${CMAKE_GENERATOR}
          -DREFERENCE=${work}/shock_tube.direct/data -DFILES=${tube_list}
          -DRUN_CASE=${run_case} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)
set_tests_properties(flang.install_consumer PROPERTIES
  FIXTURES_REQUIRED "flang_tree;flang_shock_tube" TIMEOUT 600)
