# Solid verification tests (closed forms); contact/fragment tests come from contact.cmake.
blast_add_catch_test(test_solid SOURCES SolidElementTest.cpp SolidLameTest.cpp SolidFractureTest.cpp CrackTopologyTest.cpp SolidMeshTest.cpp SolidRunTest.cpp SolidJointTest.cpp StableTimeStepTest.cpp
                     LIBS blastfdem::solid LABELS solid)
include(${CMAKE_CURRENT_SOURCE_DIR}/contact.cmake OPTIONAL)

# The solid run's instability check does not take the first steps' leapfrog residual of a load
# applied at once for an instability, whatever the record interval (it did at 3e-7 s: "violated by
# 100 % at t = 3e-07 s"); the balance at the end is the same as with coarser records.
blast_add_command_test(solid "solid run: records finer than two steps do not stop Example 3's block as unstable" 0
                       "energy balance:[^\n]*relative error [0-9]\\.[0-9]+e-0[4-9]"
                       run ${PROJECT_SOURCE_DIR}/models/solid/example3-block.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/fine-records
                       --set solver.end_time=1.0e-5 --set output.interval=3.0e-7)
