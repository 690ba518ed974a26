# The differential fuzzer of the C API (see README.md). It reuses the GoogleTest suites' brute
# force (tests/cpp/support), whose header brings GoogleTest's; it runs no GoogleTest test.
# Built with -ffp-contract=off (bgrid_exact_fp), like the oracle it contains.
add_executable(bgrid_fuzz_c_api fuzz_c_api.cpp)
target_include_directories(bgrid_fuzz_c_api PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/tests/cpp)  # support/brute_force.hpp
target_link_libraries(bgrid_fuzz_c_api PRIVATE
  bgrid GTest::gtest bgrid_warnings bgrid_exact_fp bgrid_native)

# A fixed set of seeds: one test per dimension, one over all three and one of large cases, each
# about 10 s of one core (about a minute in all).
foreach(dim 1 2 3)
  add_test(NAME fuzz.dim${dim} COMMAND bgrid_fuzz_c_api --seed ${dim} --dim ${dim} --cases 1000)
endforeach()
add_test(NAME fuzz.mixed COMMAND bgrid_fuzz_c_api --seed 4 --cases 1000)
add_test(NAME fuzz.large COMMAND bgrid_fuzz_c_api --seed 5 --large --cases 5)
# Sorted 1-D sets of 2^17 to 200,000 particles (the streaming stores), against the sweep oracle.
add_test(NAME fuzz.streaming COMMAND bgrid_fuzz_c_api --seed 6 --dim 1 --large --cases 12)
