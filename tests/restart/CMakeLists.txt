# Checkpoint and restart of `blastfdem run` (tests/restart/restart_runs.py): a gas, a solid and a
# coupled model run to T, and to T/2 then continued from the restart file to T, leave the same
# history bit for bit; a run killed while checkpointing continues to the same history; a changed
# model or a foreign file is refused.
if(TARGET blastfdem)
  foreach(case gas solid killed checks)
    add_test(NAME "restart: ${case} runs continued from their restart file"
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/restart_runs.py $<TARGET_FILE:blastfdem>
                     ${PROJECT_SOURCE_DIR} --case ${case})
    set_tests_properties("restart: ${case} runs continued from their restart file" PROPERTIES LABELS restart)
  endforeach()
  if(TARGET blast_coupling)
    # ~40 s in Release (two runs to 0.2 ms and one to 0.1 ms of Example 3 coupled).
    add_test(NAME "slow: restart: coupled runs continued from their restart file"
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/restart_runs.py $<TARGET_FILE:blastfdem>
                     ${PROJECT_SOURCE_DIR} --case coupled)
    set_tests_properties("slow: restart: coupled runs continued from their restart file" PROPERTIES LABELS restart
                                                                                                  TIMEOUT 900)
  endif()
endif()
