# Benchmarks of the chamber network: right-hand side and Jacobian per conduit, whole runs, and
# (with the blastfdem program) `blastfdem run` on long chains against the integration alone.
add_executable(blast_bench_network NetworkBench.cpp $<$<TARGET_EXISTS:blastfdem>:ChainCommandBench.cpp>)
target_link_libraries(blast_bench_network PRIVATE blastfdem::gas blast_bench_main)
target_compile_definitions(blast_bench_network PRIVATE BLAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET blastfdem)
  target_compile_definitions(blast_bench_network PRIVATE BLAST_PROGRAM="$<TARGET_FILE:blastfdem>")
  add_dependencies(blast_bench_network blastfdem)
endif()
