# Benchmarks (Google Benchmark), one executable per module; run them from the build tree,
# e.g. build/release/tests/bench/blast_bench_gas --benchmark_repetitions=5.
# Every benchmark links this main: the heap set up as `blastfdem run` sets it up.
add_library(blast_bench_main STATIC ${CMAKE_CURRENT_SOURCE_DIR}/BenchMain.cpp ${PROJECT_SOURCE_DIR}/src/cli/LargePages.cpp)
target_include_directories(blast_bench_main PRIVATE ${PROJECT_SOURCE_DIR}/src/cli)
target_link_libraries(blast_bench_main PUBLIC benchmark::benchmark PRIVATE blast_warnings)
include(${CMAKE_CURRENT_SOURCE_DIR}/gas.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/network.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/solid.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/contact.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/coupling.cmake OPTIONAL)
