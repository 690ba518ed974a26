# Benchmarks: separate executables that print tables; not part of the unit-test run.

# The pair finder alone: target cases, clustered input, the paper's division sweeps.
add_executable(bgrid_bench_pair_finder bench_pair_finder.cpp)
target_link_libraries(bgrid_bench_pair_finder PRIVATE bgrid bgrid_warnings bgrid_native)

if(BGRID_BUILD_TESTS)
  # A smoke run on small sizes, so that the benchmark cannot rot.
  add_test(NAME bench.pair_finder_smoke COMMAND bgrid_bench_pair_finder --quick)
endif()
