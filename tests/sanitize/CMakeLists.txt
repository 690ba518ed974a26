# The core, module bgrid, the drop-in and the legacy code under AddressSanitizer and
# UndefinedBehaviorSanitizer, and the Fortran code with -fcheck=all as well: a second build tree
# with BGRID_SANITIZE=address,undefined in which the C++ suites, the Fortran module tests and the
# drop-in's book runs (byte-identical with the golden files) must pass as they do here. Any
# finding stops its program with a non-zero status and fails the test. Registered in a build
# without sanitizers only; a sanitized build runs its whole suite sanitized anyway.
#
# Left out of the sanitized tree:
# - fortran.test_module_lifecycle_valgrind: valgrind cannot run a program built with ASan (the
#   shadow memory clashes); ASan's leak checker checks the same program instead.
if(NOT BGRID_SANITIZE)
  set(sanitizers address,undefined)
  set(tree ${CMAKE_CURRENT_BINARY_DIR}/build)

  # What the three groups run, and nothing else (no benchmarks, no accuracy study).
  set(targets bgrid_cpp_tests bgrid_allocation_tests bgrid_fpe_tests)
  foreach(dim 1 2 3)
    foreach(skf 1 2 3)
      list(APPEND targets bgrid_kernel_vs_fortran_dim${dim}_skf${skf})
    endforeach()
  endforeach()
  list(APPEND targets test_version test_module_vs_brute_force test_module_errors
       test_module_lifecycle test_module_error_stop test_module_order
       test_module_order_error_stop bgrid_fortran_bridge_tests)
  foreach(scene shock_tube shear_cavity)
    foreach(variant bgrid bgrid_own_kernel bgrid_linklist bgrid_own_kernel_linklist linklist)
      list(APPEND targets ${scene}_${variant})
    endforeach()
  endforeach()
  string(REPLACE ";" "," targets "${targets}")

  set(launcher "")
  if(CMAKE_CXX_COMPILER_LAUNCHER)
    set(launcher -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
  endif()
  add_test(NAME sanitize.build
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${tree}
            -DSANITIZE=${sanitizers} -DTARGETS=${targets} -DGENERATOR=${CMAKE_GENERATOR}
            -DCXX=${CMAKE_CXX_COMPILER} -DFORTRAN=${CMAKE_Fortran_COMPILER} ${launcher}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/sanitize_build.cmake)
  # The longest test (a build of its own): started first, so that the others run beside it.
  set_tests_properties(sanitize.build PROPERTIES
    TIMEOUT 2400 COST 10000 FIXTURES_SETUP sanitize_tree)

  # Each group runs the tree's own tests with ctest. GoogleTest cases are registered once their
  # executable is built, so in that tree the C++ suites are exactly the tests whose suite name is
  # capitalised (the other families are lower-case words).
  cmake_host_system_information(RESULT cores QUERY NUMBER_OF_LOGICAL_CORES)
  set(run_tree ${CMAKE_CTEST_COMMAND} --test-dir ${tree} --output-on-failure --no-tests=error
               --parallel ${cores})
  add_test(NAME sanitize.cpp_suites COMMAND ${run_tree} -R "^(cpp\\.)?[A-Z][A-Za-z0-9_]*\\.")
  add_test(NAME sanitize.fortran_module
    COMMAND ${run_tree} -R "^fortran\\." -E "^fortran\\.test_module_lifecycle_valgrind$")
  add_test(NAME sanitize.dropin_book COMMAND ${run_tree} -R "^dropin\\..*\\.book$")

  # The options reach the sanitized programs through the inner ctest; the user's environment
  # is left alone. Leaks are reported at exit; the stack of a use after return is checked too.
  set(asan_options halt_on_error=1 abort_on_error=0 detect_leaks=1 detect_stack_use_after_return=1
                   check_initialization_order=1 strict_init_order=1)
  set(ubsan_options halt_on_error=1 print_stacktrace=1)
  list(JOIN asan_options ":" asan_options)
  list(JOIN ubsan_options ":" ubsan_options)
  foreach(group cpp_suites fortran_module dropin_book)
    set_tests_properties(sanitize.${group} PROPERTIES
      FIXTURES_REQUIRED sanitize_tree TIMEOUT 900
      ENVIRONMENT "ASAN_OPTIONS=${asan_options};UBSAN_OPTIONS=${ubsan_options}")
  endforeach()
endif()
