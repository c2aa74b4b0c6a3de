# Checkpoint and restart of `blastfdem run` (tests/restart/restart_runs.py): a gas, a solid and a
# coupled model run to T, and to T/2 then continued from the restart file to T, leave the same
# history and snapshots bit for bit; a run killed while checkpointing continues to the same
# history; a changed model or a foreign file is refused.
function(blast_add_restart_test name case)
  # --openmp: the solid's thread count follows OMP_NUM_THREADS (without OpenMP it is always 1).
  add_test(NAME "${name}" COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/restart_runs.py
                                  $<TARGET_FILE:blastfdem> ${PROJECT_SOURCE_DIR} --case ${case}
                                  $<$<TARGET_EXISTS:OpenMP::OpenMP_CXX>:--openmp>)
  set_tests_properties("${name}" PROPERTIES LABELS restart TIMEOUT 900)
endfunction()
if(TARGET blastfdem)
  blast_add_restart_test("restart: gas models run to T and to T/2 then restarted give the same history bit for bit"
                         gas)
  blast_add_restart_test(
    "restart: a fracturing solid run to T and to T/2 then restarted gives the same history and snapshots" solid)
  blast_add_restart_test("restart: a solid run killed with SIGKILL and continued gives the same history" killed)
  blast_add_restart_test(
    "restart: a changed model, a restart file of another kind or no restart file is refused (exit 2)" checks)
  if(TARGET blast_coupling)
    # ~25 s in Release: the FEM gun of Example 2, continued before and after its bullet leaves.
    blast_add_restart_test(
      "restart: a coupled gun run to T and to T/2 then restarted, before and after the bullet leaves, is bit for bit"
      piston)
    # ~45 s in Release: Example 3 coupled to 0.2 ms and to 0.1 ms, continued in place and elsewhere.
    blast_add_restart_test(
      "slow: restart: Example 3 coupled run to T and to T/2 then restarted gives the same history bit for bit"
      coupled)
  endif()
endif()
