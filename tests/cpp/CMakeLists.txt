# GoogleTest suites of the C++ core and the C API.
add_executable(bgrid_cpp_tests
  version_test.cpp)
target_link_libraries(bgrid_cpp_tests PRIVATE bgrid GTest::gtest_main bgrid_warnings bgrid_native)
gtest_discover_tests(bgrid_cpp_tests DISCOVERY_TIMEOUT 60)
