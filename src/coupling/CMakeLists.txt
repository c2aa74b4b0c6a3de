# blastfdem::coupling: the gas network and the FEM/DEM solid together (operator splitting, chamber
# volumes from the solid, cracks filled by the gas, the effective zone). Depends on both; neither
# depends on it.
blast_add_library(coupling
                  SOURCES ChamberEnclosure.cpp EffectiveZone.cpp CrackGas.cpp CrackChambers.cpp LumpedCracks.cpp CoupledSimulation.cpp
                          CoupledSimulationRestart.cpp CoupledHistory.cpp CoupledModel.cpp CoupledRun.cpp
                  PUBLIC_DEPS blastfdem::gas blastfdem::solid blastfdem::io blastfdem::core)
