# Benchmarks: separate executables that print tables; not part of the unit-test run.
