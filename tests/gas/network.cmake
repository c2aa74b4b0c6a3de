# Tests of the chamber network, its integrator and the model-file front end.
blast_add_catch_test(test_gas_network SOURCES NetworkTest.cpp NetworkGrowthTest.cpp GasModelTest.cpp EosBatchTest.cpp
                     ChargeTest.cpp
                     LIBS blastfdem::gas LABELS gas)

# The `run` command end to end: exit statuses and messages.
if(TARGET blastfdem)
  function(blast_run_command_test name status regex)
    blast_add_command_test(gas "run command: ${name}" ${status} "${regex}" ${ARGN})
  endfunction()
  set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/run-command)
  blast_run_command_test("a model runs and reports its balances" 0
                         "mass balance:.*relative error [0-9.e+-]+\n.*energy balance:.*history:"
                         run ${PROJECT_SOURCE_DIR}/models/vessel-blowdown.yaml -o ${out}/ok)
  blast_run_command_test("a misspelt required key exits 2 pointing at the typo" 2
                         "bad-unknown-key.yaml:3: key 'chambers\\[0\\]\\.volume': required key is missing \\(did you mean it for 'volum' at line 4\\?\\)"
                         run ${data}/bad-unknown-key.yaml -o ${out}/unknown)
  blast_run_command_test("an unknown key exits 2 naming file, line, key and the allowed keys" 2
                         "bad-extra-key.yaml:5: key 'chambers\\[0\\]\\.colour': unknown key; allowed here: name, pressure, reservoir, temperature, volume, volume_from, volume_table"
                         run ${data}/bad-extra-key.yaml -o ${out}/extra)
  blast_run_command_test("a negative volume exits 2 with the allowed range" 2
                         "bad-negative-volume.yaml:4: key 'chambers\\[0\\]\\.volume': value -0\\.01 is out of range; allowed \\(0, inf\\) \\[m\\^3\\]"
                         run ${data}/bad-negative-volume.yaml -o ${out}/negative)
  blast_run_command_test("a missing model file exits 2" 2 "model: File does not exist"
                         run ${data}/no-such-model.yaml)
  blast_run_command_test("an output directory that is a file exits 2" 2 "-o: '.*' is an existing file, not a directory"
                         run ${PROJECT_SOURCE_DIR}/models/vessel-blowdown.yaml -o ${PROJECT_SOURCE_DIR}/README.md)
  blast_run_command_test("an override of a missing path exits 2" 2 "key 'eos\\.gama'"
                         run ${PROJECT_SOURCE_DIR}/models/vessel-blowdown.yaml -o ${out}/set --set eos.gama=1.3)
  blast_run_command_test("an end time that could never be reached exits 2 with the range" 2
                         "key 'solver\\.end_time': value 1e\\+308 is out of range; allowed \\(0, 1e\\+06\\]"
                         run ${PROJECT_SOURCE_DIR}/models/vessel-blowdown.yaml -o ${out}/endless --set solver.end_time=1e308)
  blast_run_command_test("more than 1e7 records exit 2 with the range" 2
                         "key 'output\\.interval': value 2e-20 is out of range; allowed \\[2e-08, 0\\.2\\]"
                         run ${PROJECT_SOURCE_DIR}/models/vessel-blowdown.yaml -o ${out}/records --set output.interval=2e-20)
endif()
