# Coupling verification: chamber volumes from the solid (exact under uniform expansion, closed
# across crack mouths), the effective zone, the splitting orders and the interface energy.
blast_add_catch_test(test_coupling SOURCES ChamberEnclosureTest.cpp CrackChambersTest.cpp EffectiveZoneTest.cpp SplittingTest.cpp
                     LIBS blastfdem::coupling LABELS coupling)
