# Fortran test programs (each uses the small check helper and exits non-zero on failure), and a
# GoogleTest program that drives module bgrid from C++ through bind(C).
add_library(bgrid_fortran_test_support STATIC
  bgrid_test_check.f90
  pair_oracle.f90)
target_link_libraries(bgrid_fortran_test_support PRIVATE bgrid_warnings)

# The legacy kernel.f as the bit reference, compiled for 2-D and the cubic spline.
set(kernel_inc_dir ${CMAKE_CURRENT_BINARY_DIR}/kernel_reference)
configure_file(kernel_param.inc ${kernel_inc_dir}/param.inc COPYONLY)
add_library(bgrid_fortran_test_kernel STATIC ${PROJECT_SOURCE_DIR}/legacy_sph/src/kernel.f)
target_include_directories(bgrid_fortran_test_kernel PRIVATE ${kernel_inc_dir})
target_link_libraries(bgrid_fortran_test_kernel PRIVATE bgrid_exact_fp bgrid_warnings)

function(bgrid_fortran_test name)
  add_executable(${name} ${name}.f90)
  target_link_libraries(${name} PRIVATE bgrid_fortran bgrid_fortran_test_support bgrid_warnings
                                        ${ARGN})
  add_test(NAME fortran.${name} COMMAND ${name})
endfunction()

bgrid_fortran_test(test_version)
bgrid_fortran_test(test_module_vs_brute_force bgrid_fortran_test_kernel)
bgrid_fortran_test(test_module_errors)
bgrid_fortran_test(test_module_lifecycle)
bgrid_fortran_test(test_module_order)

# Without stat, a failure stops the program with the library's message.
add_executable(test_module_error_stop test_module_error_stop.f90)
target_link_libraries(test_module_error_stop PRIVATE bgrid_fortran bgrid_warnings)
add_test(NAME fortran.test_module_error_stop
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:test_module_error_stop>
          "-DREGEX=bgrid: particle 3: x\\(1\\) is NaN"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_error_stop.cmake)
set_tests_properties(fortran.test_module_error_stop PROPERTIES FAIL_REGULAR_EXPRESSION "NOT STOPPED")
add_executable(test_module_order_error_stop test_module_order_error_stop.f90)
target_link_libraries(test_module_order_error_stop PRIVATE bgrid_fortran bgrid_warnings)
add_test(NAME fortran.test_module_order_error_stop
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:test_module_order_error_stop>
          "-DREGEX=bgrid: find: order = 7 is neither BGRID_ORDER_CANONICAL \\(0\\) nor BGRID_ORDER_ANY \\(1\\)"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_error_stop.cmake)
set_tests_properties(fortran.test_module_order_error_stop PROPERTIES
  FAIL_REGULAR_EXPRESSION "NOT STOPPED")

# Creating and destroying finders many times leaks nothing (valgrind, definite and indirect
# leaks; the OpenMP runtime's thread pool is reachable, not lost).
find_program(BGRID_VALGRIND valgrind)
if(BGRID_VALGRIND)
  add_test(NAME fortran.test_module_lifecycle_valgrind
    COMMAND ${BGRID_VALGRIND} --error-exitcode=1 --leak-check=full
            --errors-for-leak-kinds=definite,indirect $<TARGET_FILE:test_module_lifecycle>)
else()
  # The test is still there, and fails, so that a run without valgrind cannot pass unseen.
  message(WARNING "valgrind (Debian package valgrind) not found: the leak test will fail")
  add_test(NAME fortran.test_module_lifecycle_valgrind
    COMMAND ${CMAKE_COMMAND} -E echo "valgrind not found: apt-get install -y valgrind")
  set_tests_properties(fortran.test_module_lifecycle_valgrind PROPERTIES
    FAIL_REGULAR_EXPRESSION "valgrind not found")
endif()

# module bgrid against the C API, from GoogleTest.
add_executable(bgrid_fortran_bridge_tests module_bridge.f90 module_bridge_test.cpp)
target_link_libraries(bgrid_fortran_bridge_tests PRIVATE bgrid_fortran GTest::gtest_main
                                                         bgrid_warnings)
set_target_properties(bgrid_fortran_bridge_tests PROPERTIES LINKER_LANGUAGE CXX)
gtest_discover_tests(bgrid_fortran_bridge_tests TEST_PREFIX fortran. DISCOVERY_TIMEOUT 60)
