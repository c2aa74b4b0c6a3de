# Coupling benchmarks: the coupled Example 3's macro step split into solid, gas and coupling work.
if(TARGET blast_coupling)
  add_executable(blast_bench_coupling ${CMAKE_CURRENT_SOURCE_DIR}/CouplingBench.cpp)
  target_link_libraries(blast_bench_coupling PRIVATE blast_bench_main blastfdem::coupling blast_warnings)
  target_compile_definitions(blast_bench_coupling PRIVATE BLAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
