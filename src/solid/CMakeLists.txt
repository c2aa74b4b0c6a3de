# FEM/DEM solid library. Contact and fragment sources are listed in contact.cmake.
include(${CMAKE_CURRENT_SOURCE_DIR}/contact.cmake)
set(BLAST_SOLID_SOURCES
    Mesh.cpp MeshGenerator.cpp ElasticMaterial.cpp CohesiveLaw.cpp RankineCriterion.cpp TimeTable.cpp
    BoundaryConditions.cpp EnergyBalance.cpp CrackNetwork.cpp SolidModel.cpp SolidHistory.cpp VtuWriter.cpp SolidRun.cpp)
set(BLAST_SOLID_PRIVATE_DEPS ${GMSH_LIBRARY})
if(TARGET OpenMP::OpenMP_CXX)
  list(APPEND BLAST_SOLID_PRIVATE_DEPS OpenMP::OpenMP_CXX)
endif()
blast_add_library(solid SOURCES ${BLAST_SOLID_SOURCES} ${BLAST_SOLID_CONTACT_SOURCES}
                  PUBLIC_DEPS blastfdem::io blastfdem::core Eigen3::Eigen
                  PRIVATE_DEPS ${BLAST_SOLID_PRIVATE_DEPS})
target_include_directories(blast_solid PRIVATE ${GMSH_INCLUDE_DIR})
