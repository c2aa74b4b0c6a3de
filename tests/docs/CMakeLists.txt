# The README against the code: every key the readers of the models in models/ ask for (their own
# catalogue, `blastfdem run MODEL --keys`) is named in README.md, and a table row for it states the
# readers' unit, default and range. And `run --check` / `--keys`
# themselves.
if(TARGET blastfdem)
  add_test(NAME "docs: every key the models take is in the README, its table row agreeing on unit, default and range"
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/readme_keys.py $<TARGET_FILE:blastfdem>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties("docs: every key the models take is in the README, its table row agreeing on unit, default and range" PROPERTIES LABELS docs)
endif()
blast_add_command_test(core "run --keys lists the keys a model leaves at their defaults, with default and range" 0
                       "solver\\.max_step +- +0 +\\[0, inf\\) +s"
                       run ${PROJECT_SOURCE_DIR}/models/vessel-blowdown.yaml --keys)
blast_add_command_test(core "run --check refuses a key no reader takes (exit 2), writing nothing" 2
                       "solver\\.max_stp': no such key in the model \\(--set solver\\.max_stp=1\\)"
                       run ${PROJECT_SOURCE_DIR}/models/vessel-blowdown.yaml --check --set solver.max_stp=1)
