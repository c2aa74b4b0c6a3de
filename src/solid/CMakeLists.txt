# FEM/DEM solid library. Contact and fragment sources are listed in contact.cmake.
include(${CMAKE_CURRENT_SOURCE_DIR}/contact.cmake)
set(BLAST_SOLID_SOURCES
    Mesh.cpp MeshGenerator.cpp GmshApi.cpp ElasticMaterial.cpp CohesiveLaw.cpp RankineCriterion.cpp CrackInitiation.cpp TimeTable.cpp
    BoundaryConditions.cpp EnergyBalance.cpp CrackNetwork.cpp CrackTopology.cpp CohesiveInterfaces.cpp JointPath.cpp SurfaceLoads.cpp Topology.cpp RegionMotion.cpp SolidModel.cpp SolidModelErosion.cpp SolidModelFracture.cpp SolidModelQueries.cpp SolidModelRestart.cpp SolidHistory.cpp VtuWriter.cpp SolidRun.cpp)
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
# dlopen takes the library's SONAME (libgmsh.so.4.8 on Debian 12), so a point update of the package
# keeps working; without objdump, the file the development link points to.
get_filename_component(BLAST_GMSH_RUNTIME "${GMSH_LIBRARY}" REALPATH)
if(CMAKE_OBJDUMP)
  execute_process(COMMAND ${CMAKE_OBJDUMP} -p "${BLAST_GMSH_RUNTIME}" OUTPUT_VARIABLE BLAST_GMSH_HEADERS ERROR_QUIET)
  if(BLAST_GMSH_HEADERS MATCHES "SONAME[ \t]+([^ \t\r\n]+)")
    set(BLAST_GMSH_RUNTIME "${CMAKE_MATCH_1}")
  endif()
endif()
set_source_files_properties(GmshApi.cpp PROPERTIES COMPILE_DEFINITIONS "BLAST_GMSH_LIBRARY=\"${BLAST_GMSH_RUNTIME}\"")
