# Conduit flux over the whole back-pressure range, Reynolds-number friction, crack flow.
blast_add_catch_test(test_gas_crackflow SOURCES ConduitSweepTest.cpp ViscousConduitTest.cpp CrackFlowNetworkTest.cpp ConduitAtlasTest.cpp LIBS blastfdem::gas LABELS gas)
