# Benchmarks (Google Benchmark), one executable per module; run them from the build tree,
# e.g. build/release/tests/bench/blast_bench_gas --benchmark_repetitions=5.
include(${CMAKE_CURRENT_SOURCE_DIR}/gas.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/network.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/solid.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/contact.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/coupling.cmake OPTIONAL)
