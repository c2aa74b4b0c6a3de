# Gas physics of blastfdem::gas (owned by the gas-physics work): EOS, compressible-flow
# relations and the conduit solver. Paths relative to src/gas.
set(BLAST_GAS_PHYSICS_SOURCES
    EquationOfState.cpp
    IdealGas.cpp
    DensityPowerEos.cpp
    NobleAbelEos.cpp
    EosRegistry.cpp
    IsentropicFlow.cpp
    FannoFlow.cpp
    GeneralizedFlow.cpp
    ConduitGeometry.cpp
    ConduitSolver.cpp
    ConduitCharacteristic.cpp
    RealGasIsentrope.cpp
    RealGasDuctFlow.cpp
    RealGasConduit.cpp
    RealGasCharacteristic.cpp)
