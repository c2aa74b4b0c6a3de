include(${CMAKE_CURRENT_SOURCE_DIR}/physics.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/network.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/crackflow.cmake OPTIONAL)
