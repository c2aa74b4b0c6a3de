# Finds every dependency and says which Debian package provides a missing one.
# Also used by the installed package config, so a consumer gets the same targets.
include(CMakeFindDependencyMacro)

macro(blast_require package debian)
  find_package(${package} ${ARGN} QUIET)
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR "blastfdem: dependency '${package}' not found. "
                        "On Debian install it with: apt-get install ${debian} "
                        "(or run share/install-debian-deps.sh as root).")
  endif()
endmacro()

blast_require(SUNDIALS libsundials-dev CONFIG)
blast_require(Eigen3 libeigen3-dev CONFIG)
blast_require(Boost libboost-math-dev)
blast_require(yaml-cpp libyaml-cpp-dev CONFIG)
blast_require(netCDF libnetcdf-dev CONFIG)
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp INTERFACE IMPORTED)
  set_target_properties(yaml-cpp::yaml-cpp PROPERTIES INTERFACE_LINK_LIBRARIES yaml-cpp)
endif()

if(BLAST_CONSUMER)
  # blastfdem::calib links NLopt, and blastfdem::gas and blastfdem::solid OpenMP where it was
  # found (static libraries carry their link dependencies).
  find_package(NLopt QUIET CONFIG)
  find_package(OpenMP QUIET COMPONENTS CXX)
endif()

if(NOT BLAST_CONSUMER)
  find_package(OpenMP COMPONENTS CXX) # optional: the gas's table columns and the solid's loops
  blast_require(CLI11 libcli11-dev CONFIG)
  if(BLAST_BUILD_CALIB)
    blast_require(NLopt libnlopt-cxx-dev CONFIG)
  endif()
  if(BLAST_BUILD_SOLID)
    # Gmsh's C API header (the solid opens the library at run time; src/solid/GmshApi.h).
    find_path(GMSH_INCLUDE_DIR gmshc.h)
    find_library(GMSH_LIBRARY gmsh)
    if(NOT GMSH_INCLUDE_DIR OR NOT GMSH_LIBRARY)
      message(FATAL_ERROR "blastfdem: Gmsh's C API not found. On Debian: apt-get install libgmsh-dev "
                          "(or configure with -DBLAST_BUILD_SOLID=OFF for the gas library alone).")
    endif()
  endif()
  if(BLAST_BUILD_TESTS)
    blast_require(Catch2 catch2 CONFIG)
  endif()
  if(BLAST_BUILD_BENCHMARKS)
    blast_require(benchmark libbenchmark-dev CONFIG)
  endif()
endif()
