# Solid benchmarks (owned by the solid core): triangle-steps per second of the FEM/DEM solver.
if(TARGET blast_solid)
  add_executable(blast_bench_solid ${CMAKE_CURRENT_SOURCE_DIR}/SolidBench.cpp)
  target_link_libraries(blast_bench_solid PRIVATE blast_bench_main blastfdem::solid blast_warnings)
endif()
