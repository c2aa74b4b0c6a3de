# Coupling verification: chamber volumes from the solid (exact under uniform expansion, closed
# across crack mouths), the effective zone, the splitting orders and the interface energy.
blast_add_catch_test(test_coupling SOURCES ChamberEnclosureTest.cpp CrackChambersTest.cpp EffectiveZoneTest.cpp PistonTest.cpp
                     SplittingTest.cpp
                     LIBS blastfdem::coupling LABELS coupling)

# Example 3 end to end over its first 0.2 ms, with cracks on both of the borehole's chambers: the
# run's interface work stays within the coupling's 1e-3 of the gas energy (1.5e-5 measured; when
# the two chambers' crack volumes went to each other's crack chambers it was 7e-3 by 0.2 ms).
# "slow: " (15-20 s in Release), so the sanitizer preset leaves it out. (Under ASan Gmsh's mesher
# used to fail on this slot with a bad free, its Eigen temporaries resolving to the sanitized
# binary's instantiation; opened with dlopen, RTLD_LOCAL, it meshes the slot there too.)
blast_add_command_test(coupling "slow: coupled run: Example 3's first 0.2 ms keep the interface work within 1e-3" 0
                       "interface: [^\n]*mismatch [0-9]\\.[0-9]+e-(0[4-9]|[1-9][0-9]) of the gas energy"
                       run ${PROJECT_SOURCE_DIR}/models/example3-coupled.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/example3-coupled
                       --set solver.end_time=2.0e-4 --set output.interval=1.0e-5 --set output.snapshot_interval=1.0e-3)

# `cracks: lumped` on the twin borehole (~2 s): two chambers and one vent, balances, the interface
# work, the cracks' volume in the borehole's gas, venting, more work than crack conduits.
if(TARGET blastfdem)
  add_test(NAME "coupled run: lumped cracks hold the borehole's gas and vent it past the zone"
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/lumped_cracks.py $<TARGET_FILE:blastfdem>
                   ${PROJECT_SOURCE_DIR}/models/borehole-twin.yaml ${CMAKE_CURRENT_BINARY_DIR}/lumped-cracks)
  set_tests_properties("coupled run: lumped cracks hold the borehole's gas and vent it past the zone"
                       PROPERTIES LABELS coupling)
endif()

# Bad input of a coupled model, refused before anything runs (`--check`, exit 2, naming the key):
# a zone that leaves out the chamber's wall would vent every crack from the start; a front that
# never crosses the wall would load all of it at once; an opening named like a block edge would
# merge the two boundaries.
set(example3 ${PROJECT_SOURCE_DIR}/models/example3-coupled.yaml)
blast_add_command_test(coupling "coupled model: an effective zone must contain its chamber's wall" 2
                       "example3-coupled.yaml:[0-9]+: key 'coupling.chambers\\[0\\].effective_zone': must contain the wall of chamber 'column'"
                       run ${example3} --check --set coupling.chambers.0.effective_zone.rectangle.upper.0=1.0
                       --set coupling.chambers.0.effective_zone.rectangle.upper.1=1.0)
blast_add_command_test(coupling "coupled model: a detonation front must cross its chamber's wall" 2
                       "key 'coupling.chambers\\[0\\].front.from': the front's path from 5 to 6 m along y must cross the wall"
                       run ${example3} --check --set coupling.chambers.0.front.from=5 --set coupling.chambers.0.front.to=6)
blast_add_command_test(coupling "coupled model: a hole may not take a block edge's name" 2
                       "key 'solid.mesh.block.holes\\[0\\].name': must not be empty nor a name of the block's edges"
                       run ${PROJECT_SOURCE_DIR}/models/borehole-twin.yaml --check --set solid.mesh.block.holes.0.name=left)
