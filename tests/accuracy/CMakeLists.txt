# What accuracy costs in time, and hard cases that stay stable (issue 7): the reference solutions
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
