# FEM/DEM solid library. Contact and fragment sources are listed in contact.cmake.
include(${CMAKE_CURRENT_SOURCE_DIR}/contact.cmake)
set(BLAST_SOLID_SOURCES
    Mesh.cpp MeshGenerator.cpp GmshApi.cpp ElasticMaterial.cpp CohesiveLaw.cpp RankineCriterion.cpp TimeTable.cpp
    BoundaryConditions.cpp EnergyBalance.cpp CrackNetwork.cpp SolidModel.cpp SolidHistory.cpp VtuWriter.cpp SolidRun.cpp)
# Gmsh is opened with dlopen on the first mesh job (GmshApi), not linked: loading it and its ~90
# libraries costs every process ~0.19 s of CPU, also those that mesh nothing.
set(BLAST_SOLID_PRIVATE_DEPS ${CMAKE_DL_LIBS})
if(TARGET OpenMP::OpenMP_CXX)
  list(APPEND BLAST_SOLID_PRIVATE_DEPS OpenMP::OpenMP_CXX)
endif()
blast_add_library(solid SOURCES ${BLAST_SOLID_SOURCES} ${BLAST_SOLID_CONTACT_SOURCES}
                  PUBLIC_DEPS blastfdem::io blastfdem::core Eigen3::Eigen
                  PRIVATE_DEPS ${BLAST_SOLID_PRIVATE_DEPS})
target_include_directories(blast_solid PRIVATE ${GMSH_INCLUDE_DIR})
get_filename_component(BLAST_GMSH_RUNTIME "${GMSH_LIBRARY}" REALPATH)
set_source_files_properties(GmshApi.cpp PROPERTIES COMPILE_DEFINITIONS "BLAST_GMSH_LIBRARY=\"${BLAST_GMSH_RUNTIME}\"")
