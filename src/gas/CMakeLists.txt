# blastfdem::gas: EOS, compressible-flow relations and conduits (physics.cmake), and the
# chamber network with its integrator (network.cmake). Depends on no solid code.
include(${CMAKE_CURRENT_SOURCE_DIR}/physics.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/network.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/crackflow.cmake OPTIONAL)
if(BLAST_GAS_PHYSICS_SOURCES OR BLAST_GAS_NETWORK_SOURCES)
  # OpenMP (optional): a real-gas table's column solves its nodes on the threads.
  set(BLAST_GAS_PRIVATE_DEPS ${BLAST_GAS_NETWORK_DEPS})
  if(TARGET OpenMP::OpenMP_CXX)
    list(APPEND BLAST_GAS_PRIVATE_DEPS OpenMP::OpenMP_CXX)
  endif()
  blast_add_library(gas SOURCES ${BLAST_GAS_PHYSICS_SOURCES} ${BLAST_GAS_NETWORK_SOURCES}
                    ${BLAST_GAS_CRACKFLOW_SOURCES}
                    PUBLIC_DEPS blastfdem::io blastfdem::core Boost::headers
                    PRIVATE_DEPS ${BLAST_GAS_PRIVATE_DEPS})
  # Where `eos: {set: NAME}` finds NAME.yaml when the model file's folders do not have it.
  set_property(SOURCE GasModel.cpp APPEND PROPERTY COMPILE_DEFINITIONS
               BLAST_INSTALLED_MODELS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/blastfdem/models"
               BLAST_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
endif()
