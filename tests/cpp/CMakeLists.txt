# GoogleTest suites of the C++ core and the C API.
# Every suite is built with -ffp-contract=off (bgrid_exact_fp), like the brute-force oracle it
# contains, so that the oracle rounds as the legacy Fortran does.
add_executable(bgrid_cpp_tests
  version_test.cpp
  kernel_test.cpp
  exact_radius_test.cpp
  pair_finder_test.cpp
  edge_cases_test.cpp
  c_api_test.cpp
  simd_isa_test.cpp
  work_split_test.cpp
  output_slots_test.cpp
  run_grid_test.cpp
  run_search_test.cpp
  input_scan_test.cpp
  concurrency_test.cpp
  order_test.cpp
  kept_tail_test.cpp
  bounding_grid_test.cpp)
target_include_directories(bgrid_cpp_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}
  # internal headers under test (exact_radius, simd_isa, work_split, output_slots, run_grid,
  # run_search, input_scan, the search driver and the bounding grid)
  ${PROJECT_SOURCE_DIR}/cpp/src)
target_link_libraries(bgrid_cpp_tests PRIVATE
  bgrid GTest::gtest_main bgrid_warnings bgrid_exact_fp bgrid_native)
gtest_discover_tests(bgrid_cpp_tests TEST_PREFIX cpp. DISCOVERY_TIMEOUT 60)

# The global operator new is replaced here to count allocations, so this suite has its own
# executable.
add_executable(bgrid_allocation_tests allocation_test.cpp)
target_include_directories(bgrid_allocation_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bgrid_allocation_tests PRIVATE
  bgrid GTest::gtest_main bgrid_warnings bgrid_exact_fp bgrid_native)
gtest_discover_tests(bgrid_allocation_tests TEST_PREFIX cpp. DISCOVERY_TIMEOUT 60)

# The finder with floating-point traps on (invalid, division by zero, overflow), as Fortran
# programs built with -ffpe-trap run it. A trap kills the process, so this suite has its own
# executable (and CTest runs each of its tests in a process of its own).
add_executable(bgrid_fpe_tests fpe_test.cpp)
target_include_directories(bgrid_fpe_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/cpp/src)  # simd_isa.hpp, to run every instruction set
target_link_libraries(bgrid_fpe_tests PRIVATE
  bgrid GTest::gtest_main bgrid_warnings bgrid_exact_fp bgrid_native)
gtest_discover_tests(bgrid_fpe_tests TEST_PREFIX cpp. DISCOVERY_TIMEOUT 60)

# The kernels against legacy_sph's Fortran kernel, bit for bit: one executable per (dim, skf),
# each with the Fortran routine compiled against a generated param.inc. kernel.f is copied next
# to its param.inc, because Fortran looks for included files beside the source first. It is
# compiled with optimisation in every build type: gfortran expands integer powers such as
# q**5 into multiplications only when optimising (at -O0 it calls __powidf2, which rounds
# differently), and the optimised expansion is the legacy reference.
set(legacy_kernel_source ${PROJECT_SOURCE_DIR}/legacy_sph/src/kernel.f)
foreach(dim 1 2 3)
  foreach(skf 1 2 3)
    set(tag dim${dim}_skf${skf})
    set(dir ${CMAKE_CURRENT_BINARY_DIR}/legacy_kernel_${tag})
    set(BGRID_TEST_DIM ${dim})
    set(BGRID_TEST_SKF ${skf})
    configure_file(legacy_kernel/param.inc.in ${dir}/param.inc @ONLY)
    configure_file(${legacy_kernel_source} ${dir}/kernel.f COPYONLY)
    add_library(legacy_kernel_${tag} OBJECT
      ${dir}/kernel.f
      legacy_kernel/legacy_kernel_bridge.f90)
    set_target_properties(legacy_kernel_${tag} PROPERTIES
      Fortran_MODULE_DIRECTORY ${dir}/modules)
    target_link_libraries(legacy_kernel_${tag} PRIVATE bgrid_exact_fp)
    target_compile_options(legacy_kernel_${tag} PRIVATE -O2)

    add_executable(bgrid_kernel_vs_fortran_${tag} kernel_vs_fortran_test.cpp)
    target_compile_definitions(bgrid_kernel_vs_fortran_${tag} PRIVATE
      BGRID_TEST_DIM=${dim} BGRID_TEST_SKF=${skf})
    target_include_directories(bgrid_kernel_vs_fortran_${tag} PRIVATE
      ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/cpp/src)  # simd_isa.hpp, support/
    target_link_libraries(bgrid_kernel_vs_fortran_${tag} PRIVATE
      legacy_kernel_${tag} bgrid GTest::gtest_main bgrid_warnings bgrid_exact_fp bgrid_native)
    gtest_discover_tests(bgrid_kernel_vs_fortran_${tag}
      TEST_PREFIX cpp. TEST_SUFFIX .dim${dim}_skf${skf} DISCOVERY_TIMEOUT 60)
  endforeach()
endforeach()
