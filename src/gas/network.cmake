# The chamber network, its integrator and the model-file front end (the lead's part of blastfdem::gas).
set(BLAST_GAS_NETWORK_SOURCES
    ChamberNetwork.cpp
    FlowTables.cpp
    ChamberNetworkFlow.cpp
    Detonation.cpp
    GasCheckpoint.cpp
    GasHistory.cpp
    GasModel.cpp
    GasRun.cpp
    MovingBody.cpp
    NetworkBalance.cpp
    NetworkIntegrator.cpp)
set(BLAST_GAS_NETWORK_DEPS SUNDIALS::arkode_shared SUNDIALS::sunlinsolklu_shared
                           SUNDIALS::sunmatrixsparse_shared SUNDIALS::nvecserial_shared)
