# Calibration tests: the mock-evaluator tests need nothing else; the twin experiment runs the
# real `blastfdem` executable on models/vessel-blowdown.yaml.
blast_add_catch_test(test_calib
  SOURCES CsvTableTest.cpp TargetsTest.cpp OptimizerTest.cpp SensitivityTest.cpp CalibrationSpecTest.cpp
          CalibrationTest.cpp SubprocessEvaluatorTest.cpp
  LIBS blastfdem::calib LABELS calib)
target_link_libraries(test_calib PRIVATE Eigen3::Eigen)
target_include_directories(test_calib PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(TARGET blastfdem)
  blast_add_catch_test(test_calib_twin SOURCES TwinExperimentTest.cpp Example2CalibrationTest.cpp LIBS blastfdem::calib LABELS calib)
  target_compile_definitions(test_calib_twin PRIVATE BLASTFDEM_EXECUTABLE="$<TARGET_FILE:blastfdem>"
                                                  BLAST_SOURCE_DIR_FALLBACK="${PROJECT_SOURCE_DIR}")
  target_include_directories(test_calib_twin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(test_calib_twin blastfdem)
  if(BLAST_BUILD_BENCHMARKS)
    # Speed of evaluations (run by hand, not a test): blast_bench_calib.
    add_executable(blast_bench_calib CalibrationBench.cpp)
    target_link_libraries(blast_bench_calib PRIVATE blast_bench_main blastfdem::calib blast_warnings)
    target_compile_definitions(blast_bench_calib PRIVATE BLASTFDEM_EXECUTABLE="$<TARGET_FILE:blastfdem>"
                                                         BLAST_SOURCE_DIR_FALLBACK="${PROJECT_SOURCE_DIR}")
    add_dependencies(blast_bench_calib blastfdem)
  endif()
endif()
