# Flow in cracks: Reynolds-number friction, gas viscosity, the conduit solved with both.
set(BLAST_GAS_CRACKFLOW_SOURCES FrictionFactor.cpp GasViscosity.cpp ViscousConduit.cpp ConduitAtlas.cpp)
