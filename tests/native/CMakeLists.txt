# Correctness does not depend on -march=native: a second build tree of the core with
# BGRID_NATIVE=ON, whose C++ suites (the finder against the brute force, the kernels and the
# finder's vector kernels against the Fortran kernel, every instruction set) must pass as they do
# in the portable build. Registered in the portable build only; a native build runs the whole
# suite natively anyway.
if(NOT BGRID_NATIVE)
  set(targets bgrid_cpp_tests bgrid_allocation_tests)
  foreach(dim 1 2 3)
    foreach(skf 1 2 3)
      list(APPEND targets bgrid_kernel_vs_fortran_dim${dim}_skf${skf})
    endforeach()
  endforeach()
  string(REPLACE ";" "," targets "${targets}")
  add_test(NAME native.cpp_suites
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DBUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}/build -DTARGETS=${targets}
            -DGENERATOR=${CMAKE_GENERATOR} -DCTEST=${CMAKE_CTEST_COMMAND}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/native_build.cmake)
  # The longest test (a build of its own): started first, so that the others run beside it.
  set_tests_properties(native.cpp_suites PROPERTIES TIMEOUT 900 COST 10000)
endif()
