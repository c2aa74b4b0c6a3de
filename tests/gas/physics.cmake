# Gas physics tests (EOS, compressible-flow relations, conduit solver) and `blastfdem flow`.
blast_add_catch_test(test_gas_physics SOURCES EosTest.cpp FlowRelationsTest.cpp ConduitTest.cpp
                     LIBS blastfdem::gas LABELS gas)
# Real-gas conduits (isentrope, duct flow, the Phi(Pb/P0, ln Z) table).
set(BLAST_GAS_REALGAS_TEST_LIBS blastfdem::gas)
if(TARGET OpenMP::OpenMP_CXX)
  list(APPEND BLAST_GAS_REALGAS_TEST_LIBS OpenMP::OpenMP_CXX) # its tables' columns on 1 and 3 threads
endif()
blast_add_catch_test(test_gas_realgas SOURCES RealGasConduitTest.cpp LIBS ${BLAST_GAS_REALGAS_TEST_LIBS}
                     LABELS gas)

if(TARGET blastfdem)
  # name; expected exit status; regex the output must match; arguments after `flow`.
  function(blast_flow_command_test name status regex)
    blast_add_command_test(gas "flow command: ${name}" ${status} "${regex}" flow ${ARGN})
  endfunction()
  # A/A* = 1.6875 exactly at M = 2, gamma = 1.4; fL*/D = 1.0691 at M = 0.5 (NACA Report 1135).
  blast_flow_command_test("isentropic forward" 0 "A/A\\* +1\\.6875\n" isentropic --gamma 1.4 --mach 2)
  blast_flow_command_test("isentropic inverse supersonic json" 0 "\"mach\": 2[,}]" isentropic --gamma 1.4
                          --area-ratio 1.6875 --branch supersonic --json)
  blast_flow_command_test("fanno forward json" 0 "\"friction_parameter\": 1\\.06906" fanno --gamma 1.4 --mach 0.5
                          --json)
  blast_flow_command_test("fanno inverse" 0 "M +0\\.5(0000000[0-9]*)?\n" fanno --gamma 1.4 --fld 1.06906031272)
  blast_flow_command_test("bad gamma" 2 "--gamma.*\\(1, 3\\]" isentropic --gamma 0.9 --mach 1)
  blast_flow_command_test("two inputs" 2 "exactly one of" isentropic --gamma 1.4 --mach 1 --area-ratio 2)
  blast_flow_command_test("area ratio below 1" 2 "--area-ratio.*\\[1, inf\\)" isentropic --gamma 1.4
                          --area-ratio 0.5)
  blast_flow_command_test("supersonic fld above limit" 2 "--fld" fanno --gamma 1.4 --fld 0.9 --branch supersonic)
  blast_flow_command_test("unknown relation" 2 "isentropic" rayleigh --gamma 1.4 --mach 1)
endif()
