# Tests (GoogleTest suites, Fortran test programs, end-to-end checks) and benchmarks.
if(BGRID_BUILD_TESTS)
  include(GoogleTest)
  add_subdirectory(cpp)
  add_subdirectory(fortran)
endif()
