# Fuzz test of the input side (tests/fuzz/fuzz_inputs.py): 300 mutants of the models and of a
# calibration file, a fixed seed, each run by the real program. About 90 s on 2 cores, hence a
# "slow: " test: the sanitizer preset leaves it out (300 runs of the sanitized program take too long).
if(TARGET blastfdem)
  add_test(NAME "slow: fuzz: 300 mutated model and calibration files end with exit 0, 1 or 2 and clear messages"
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_inputs.py $<TARGET_FILE:blastfdem>
                   ${PROJECT_SOURCE_DIR} --cases 300 --jobs 2)
  set_tests_properties("slow: fuzz: 300 mutated model and calibration files end with exit 0, 1 or 2 and clear messages"
                       PROPERTIES LABELS fuzz TIMEOUT 900 PROCESSORS 2)
endif()
