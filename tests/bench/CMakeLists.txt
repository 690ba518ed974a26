# Benchmarks: separate executables and scripts that write tables and figures; not part
# of the unit-test run. tests/bench/run_all.sh runs them all; the smoke tests (bench.*) run each
# one on a tiny size.

find_package(nanoflann CONFIG QUIET)
bgrid_require(nanoflann_FOUND "nanoflann (nanoflannConfig.cmake), the benchmark's k-d tree peer"
              libnanoflann-dev)
find_program(BGRID_GNUPLOT gnuplot)
bgrid_require(BGRID_GNUPLOT "gnuplot, which draws the benchmark figures" gnuplot-nox)

string(TOUPPER "${CMAKE_BUILD_TYPE}" bench_build_type)
if(NOT bench_build_type STREQUAL "RELEASE")
  message(STATUS "bgrid benchmarks: build type '${CMAKE_BUILD_TYPE}', not Release: the "
                 "benchmark tables will say so")
endif()

# The options every method of the pair-search benchmark is compiled with, on top of the build
# type's flags: those of the bgrid library itself (cpp/CMakeLists.txt), so that no method is
# compiled differently. gfortran has -fno-math-errno by default; it is stated anyway.
add_library(bench_method_flags INTERFACE)
target_compile_options(bench_method_flags INTERFACE
  $<$<COMPILE_LANGUAGE:CXX,Fortran>:-ffp-contract=off -fno-math-errno>)
target_link_libraries(bench_method_flags INTERFACE bgrid_native)

set(bench_gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(legacy_src ${LEGACY_SPH_DIR}/src)

# Sizes of the legacy param.inc per dimension: maxn covers the largest set (1e6 particles and 8
# outliers); max_interaction its pairs with room to spare; maxng* the largest grid init_grid
# chooses for those sets (1-D: n/3 cells; 2-D: about 580 x 580; 3-D: about 70^3).
set(BENCH_MAXN 1100000)
set(bench_max_interaction_1 8000000)
set(bench_max_interaction_2 20000000)
set(bench_max_interaction_3 40000000)
set(bench_maxng_1 "${BENCH_MAXN};1;1")
set(bench_maxng_2 "1000;1000;1")
set(bench_maxng_3 "128;128;128")

# The expert cell-list baseline (cell_list.hpp), one library for the three dimensions.
add_library(bench_cell_list STATIC cell_list.cpp)
target_link_libraries(bench_cell_list PRIVATE bgrid bench_method_flags bgrid_warnings)
if(TARGET OpenMP::OpenMP_CXX)
  target_link_libraries(bench_cell_list PUBLIC OpenMP::OpenMP_CXX)
endif()

foreach(dim 1 2 3)
  set(BENCH_DIM ${dim})
  set(BENCH_MAX_INTERACTION ${bench_max_interaction_${dim}})
  list(GET bench_maxng_${dim} 0 BENCH_MAXNGX)
  list(GET bench_maxng_${dim} 1 BENCH_MAXNGY)
  list(GET bench_maxng_${dim} 2 BENCH_MAXNGZ)
  set(BENCH_BUILD_TYPE ${CMAKE_BUILD_TYPE})
  configure_file(legacy/param.inc.in ${bench_gen}/${dim}d/param.inc @ONLY)
  configure_file(bench_config.hpp.in ${bench_gen}/${dim}d/bench_config.hpp @ONLY)

  # The legacy searches with this dimension's param.inc, and their C bridge.
  add_library(bench_legacy_${dim}d STATIC
    ${legacy_src}/direct_find.f ${legacy_src}/link_list.f ${legacy_src}/init_grid.f
    ${legacy_src}/grid_geom.f ${legacy_src}/kernel.f ${LEGACY_SPH_DIR}/harness/geom.f
    legacy/legacy_bridge.f90)
  target_include_directories(bench_legacy_${dim}d PRIVATE ${bench_gen}/${dim}d ${legacy_src}
    ${LEGACY_SPH_DIR}/harness)
  target_compile_options(bench_legacy_${dim}d PRIVATE -Wno-unused-dummy-argument)
  target_link_libraries(bench_legacy_${dim}d PRIVATE bench_method_flags bgrid_warnings)
  set_target_properties(bench_legacy_${dim}d PROPERTIES
    Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/modules_${dim}d)

  add_executable(bgrid_bench_pairs_${dim}d bench_pairs.cpp)
  target_include_directories(bgrid_bench_pairs_${dim}d PRIVATE ${bench_gen}/${dim}d ${bench_gen}
                             ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(bgrid_bench_pairs_${dim}d PRIVATE bgrid bench_legacy_${dim}d bench_cell_list
                        nanoflann::nanoflann bench_method_flags bgrid_warnings)
endforeach()

# The options each target is really compiled with, per language, for the table headers: the
# benchmark's C++ and Fortran, the bgrid library, and the legacy_sph drivers of the paper study.
string(CONCAT bench_flags_content
  "#define BENCH_BASE_FLAGS_$<COMPILE_LANGUAGE> \""
  "$<IF:$<COMPILE_LANGUAGE:Fortran>,${CMAKE_Fortran_FLAGS} ${CMAKE_Fortran_FLAGS_${bench_build_type}},"
  "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${bench_build_type}}>\"\n"
  "#define BENCH_OPTIONS_$<COMPILE_LANGUAGE> \""
  "$<JOIN:$<TARGET_PROPERTY:bgrid_bench_pairs_1d,COMPILE_OPTIONS>, >\"\n"
  "#define BENCH_LEGACY_OPTIONS_$<COMPILE_LANGUAGE> \""
  "$<JOIN:$<TARGET_PROPERTY:bench_legacy_1d,COMPILE_OPTIONS>, >\"\n"
  "#define BENCH_BGRID_OPTIONS_$<COMPILE_LANGUAGE> \""
  "$<JOIN:$<TARGET_PROPERTY:bgrid_objects,COMPILE_OPTIONS>, >\"\n")
file(GENERATE OUTPUT ${bench_gen}/bench_flags_$<COMPILE_LANGUAGE>.h CONTENT "${bench_flags_content}")
string(CONCAT driver_flags_content
  "base $<IF:$<COMPILE_LANGUAGE:Fortran>,${CMAKE_Fortran_FLAGS} ${CMAKE_Fortran_FLAGS_${bench_build_type}},"
  "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${bench_build_type}}>\n"
  "drivers $<JOIN:$<TARGET_PROPERTY:shock_tube_direct,COMPILE_OPTIONS>, >\n"
  "dropin $<JOIN:$<TARGET_PROPERTY:shock_tube_bgrid,COMPILE_OPTIONS>, >\n"
  "bgrid $<JOIN:$<TARGET_PROPERTY:bgrid_objects,COMPILE_OPTIONS>, >\n"
  "build_type ${CMAKE_BUILD_TYPE}\n"
  "compiler $<IF:$<COMPILE_LANGUAGE:Fortran>,${CMAKE_Fortran_COMPILER_ID} ${CMAKE_Fortran_COMPILER_VERSION},"
  "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}>\n")
file(GENERATE OUTPUT ${bench_gen}/driver_flags_$<COMPILE_LANGUAGE>.txt
     CONTENT "${driver_flags_content}")

# Everything run_all.sh needs, under one target.
add_custom_target(bgrid_benchmarks DEPENDS
  bgrid_bench_pairs_1d bgrid_bench_pairs_2d bgrid_bench_pairs_3d
  shock_tube_direct shock_tube_linklist shock_tube_bgrid
  shear_cavity_direct shear_cavity_linklist shear_cavity_bgrid)

if(BGRID_BUILD_TESTS)
  # Smoke runs on tiny sizes, so that no benchmark and no figure can rot. Each one goes through
  # run_all.sh --quick into its own folder of the build tree; the plots use the tables of the
  # others (a CTest fixture).
  set(run_all ${CMAKE_CURRENT_SOURCE_DIR}/run_all.sh)
  set(smoke ${CMAKE_CURRENT_BINARY_DIR}/smoke)
  foreach(section pairs1d pairs2d pairs3d shock_tube cavity profile)
    add_test(NAME bench.${section}_smoke
      COMMAND ${run_all} --quick --fresh --results ${smoke}/results --work ${smoke}/work
              ${PROJECT_BINARY_DIR} ${section})
    set_tests_properties(bench.${section}_smoke PROPERTIES
      FIXTURES_SETUP bench_tables RESOURCE_LOCK bench_smoke TIMEOUT 300)
  endforeach()
  # The cell list's scalar loops (the AVX2 ones run in the smoke runs above wherever the CPU has
  # AVX2), verified against bgrid on the quick sets of every dimension.
  foreach(dim 1 2 3)
    add_test(NAME bench.cell_scalar_${dim}d_smoke
      COMMAND bgrid_bench_pairs_${dim}d --quick --cell-scalar --methods cell_any,cell_canonical
              --pairs ${CMAKE_CURRENT_BINARY_DIR}/cell_scalar_${dim}d.txt --sweep
              ${CMAKE_CURRENT_BINARY_DIR}/cell_scalar_${dim}d_sweep.txt)
    set_tests_properties(bench.cell_scalar_${dim}d_smoke PROPERTIES TIMEOUT 120)
  endforeach()
  add_test(NAME bench.plots_smoke
    COMMAND ${run_all} --quick --results ${smoke}/results --work ${smoke}/work
            ${PROJECT_BINARY_DIR} plots)
  set_tests_properties(bench.plots_smoke PROPERTIES
    FIXTURES_REQUIRED bench_tables RESOURCE_LOCK bench_smoke TIMEOUT 120)
endif()
