cmake_minimum_required(VERSION 3.22)
project(blastfdem VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Gas flow of explosions in fracturing solids: chamber networks and FEM/DEM")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BLAST_BUILD_SOLID "Build the FEM/DEM solid library (needs Gmsh)" ON)
option(BLAST_BUILD_CALIB "Build the calibration library (needs NLopt)" ON)
option(BLAST_BUILD_TESTS "Build the tests" ON)
option(BLAST_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ON)
option(BLAST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/share/cmake")
include(BlastDependencies)

add_library(blast_warnings INTERFACE)
target_compile_options(blast_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                -Wno-sign-conversion)
if(BLAST_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every library target is exported as blastfdem::<name>.
set(BLAST_EXPORTED_TARGETS "")
function(blast_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(blast_${name} ${ARG_SOURCES})
  add_library(blastfdem::${name} ALIAS blast_${name})
  set_target_properties(blast_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME blastfdem_${name})
  target_include_directories(blast_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(blast_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS}
                                                                        $<BUILD_INTERFACE:blast_warnings>)
  install(TARGETS blast_${name} EXPORT blastfdemTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  set(BLAST_EXPORTED_TARGETS ${BLAST_EXPORTED_TARGETS} blast_${name} PARENT_SCOPE)
endfunction()

add_subdirectory(src/core)
add_subdirectory(src/io)
add_subdirectory(src/gas)
if(BLAST_BUILD_SOLID AND EXISTS ${PROJECT_SOURCE_DIR}/src/solid/CMakeLists.txt)
  add_subdirectory(src/solid)
endif()
if(TARGET blast_gas AND TARGET blast_solid)
  add_subdirectory(src/coupling)
endif()
if(BLAST_BUILD_CALIB AND EXISTS ${PROJECT_SOURCE_DIR}/src/calib/CMakeLists.txt)
  add_subdirectory(src/calib)
endif()
if(TARGET blast_gas)
  add_subdirectory(src/cli)
endif()

install(DIRECTORY include/blast DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/blastfdem/models)
install(EXPORT blastfdemTargets NAMESPACE blastfdem:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/blastfdem)
configure_package_config_file(share/cmake/blastfdemConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/blastfdemConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/blastfdem)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/blastfdemConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/blastfdemConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/blastfdemConfigVersion.cmake
              share/cmake/BlastDependencies.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/blastfdem)

if(BLAST_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
