# Gas benchmarks: one conduit solve, the tabulated characteristic (network benchmarks join later).
add_executable(blast_bench_gas ConduitBench.cpp)
target_link_libraries(blast_bench_gas PRIVATE blast_bench_main blastfdem::gas blast_warnings)
