include(Catch)

add_library(blast_catch_main STATIC catch_main.cpp)
target_link_libraries(blast_catch_main PUBLIC Catch2::Catch2)
target_include_directories(blast_catch_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# blast_add_catch_test(NAME SOURCES ... LIBS ... LABELS ...): one Catch2 executable whose
# test cases are registered with CTest one by one, with the given CTest labels (the module).
# Test cases slower than ~10 s in Release have names starting with "slow: "; the sanitizer
# preset leaves them out.
function(blast_add_catch_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE blast_catch_main ${ARG_LIBS} blast_warnings)
  catch_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       PROPERTIES LABELS "${ARG_LABELS}"
                                  ENVIRONMENT "BLAST_SOURCE_DIR=${PROJECT_SOURCE_DIR};BLAST_BINARY_DIR=${PROJECT_BINARY_DIR}")
endfunction()

# blast_add_command_test(LABEL NAME STATUS REGEX ARGS...): runs `blastfdem ARGS...` and checks its
# exit status and that stdout + stderr match REGEX.
function(blast_add_command_test label name status regex)
  if(NOT TARGET blastfdem)
    return()
  endif()
  add_test(NAME "${name}"
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:blastfdem> "-DARGS=${ARGN}"
                   -DEXPECTED_STATUS=${status} "-DEXPECTED_OUTPUT=${regex}"
                   -P ${PROJECT_SOURCE_DIR}/tests/CommandCheck.cmake)
  set_tests_properties("${name}" PROPERTIES LABELS ${label})
endfunction()

add_subdirectory(core)
add_subdirectory(gas)
if(TARGET blast_solid AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/solid/CMakeLists.txt)
  add_subdirectory(solid)
endif()
if(TARGET blast_coupling)
  add_subdirectory(coupling)
endif()
if(TARGET blast_calib AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/calib/CMakeLists.txt)
  add_subdirectory(calib)
endif()
add_subdirectory(consumer)
add_subdirectory(fuzz)
add_subdirectory(restart)
add_subdirectory(docs)
if(BLAST_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
