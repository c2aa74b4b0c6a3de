# Contact benchmark (owned by the contact implementer); included by tests/bench/CMakeLists.txt.
#   build/<dir>/tests/bench/blast_bench_contact --benchmark_repetitions=3
if(TARGET blast_solid)
  add_executable(blast_bench_contact ${CMAKE_CURRENT_SOURCE_DIR}/ContactBench.cpp)
  target_link_libraries(blast_bench_contact PRIVATE blastfdem::solid blast_bench_main blast_warnings)
endif()
