# Tests at three levels (docs/design.md "Code style"): unit/ (one process), mpi/ (declared rank counts),
# integration/ (the hvi executable on decks). Benchmarks in bench/ are built, not run by ctest.
find_package(GTest REQUIRED)

set(HVI_MPIEXEC ${MPIEXEC_EXECUTABLE} --oversubscribe)
set(HVI_TEST_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

add_library(hvi_test_main STATIC support/test_main.cpp support/test_support.cpp)
target_include_directories(hvi_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(hvi_test_main PUBLIC hvi_lib GTest::gtest)
target_compile_definitions(hvi_test_main PUBLIC HVI_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                               HVI_EXECUTABLE="$<TARGET_FILE:hvi>")

# Unit tests: every tests/unit/*.cpp in one executable, run as one process (one MPI/PETSc start-up
# instead of one per test: on a machine whose host name does not resolve locally each start-up can
# wait seconds for DNS). gtest's own output names every test and failure.
file(GLOB HVI_UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(hvi_unit_tests ${HVI_UNIT_SOURCES})
target_link_libraries(hvi_unit_tests PRIVATE hvi_test_main)
# Each test file keeps its own helpers (fixtures, constants) in an anonymous namespace, with names
# that other test files use too: no unity build here (CMAKE_UNITY_BUILD, scripts/sanitize.sh).
set_target_properties(hvi_unit_tests PROPERTIES UNITY_BUILD OFF)
# The unit tests' compile, not their run, is what costs: -Og compiles a test file in about 55 % of
# the time of -O3 (2.1-3.2 s against 4.0-5.0 s here; with ASan and UBSan 7 s against 13 s at -O2),
# and the 80 files still run in seconds. Not the MPI tests: some check every step in their own
# code (sph_fe_no_passthrough on 2 ranks: 31 s at -Og against 19 s).
target_compile_options(hvi_unit_tests PRIVATE -Og)
# The headers most test files parse, compiled once: the 68 files' Release compile takes 62 s instead
# of 90 s on 2 cores (adding the most used hvi headers gains nothing more). A file that forgets one
# of these includes still compiles here, so each file keeps its own.
target_precompile_headers(hvi_unit_tests PRIVATE <gtest/gtest.h> <algorithm> <array> <cmath> <map> <numbers>
                          <random> <set> <string> <vector> <Eigen/Dense>)
add_test(NAME unit COMMAND hvi_unit_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(unit PROPERTIES ENVIRONMENT "${HVI_TEST_ENV}" LABELS unit TIMEOUT 900)

# MPI tests: one executable per tests/mpi/<name>.cpp, run once per declared rank count.
# A file declares its rank counts in a comment line "// ranks: 1 2 3". CI runs every 2-rank
# variant in the sanitized build (label "sanitized", scripts/test.sh), except for a file that
# declares "// sanitized: no" with its reason: its 2-rank variant runs in CI's Release build
# instead (a heavy physics case 4-7 times slower under the sanitizers, whose code paths smaller
# sanitized tests cover; docs/reliability.md "Sanitizers").
file(GLOB HVI_MPI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/*.cpp)
foreach(src ${HVI_MPI_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  file(STRINGS ${src} rank_line REGEX "^// ranks:")
  string(REGEX REPLACE "^// ranks:[ ]*" "" rank_list "${rank_line}")
  separate_arguments(rank_list)
  if(NOT rank_list)
    message(FATAL_ERROR "${src} must declare its rank counts in a line '// ranks: 1 2 3'")
  endif()
  file(STRINGS ${src} sanitized_line REGEX "^// sanitized: no")
  add_executable(mpi_${name} ${src})
  target_link_libraries(mpi_${name} PRIVATE hvi_test_main)
  foreach(np ${rank_list})
    set(labels "mpi;np${np}")
    if(np EQUAL 2 AND NOT sanitized_line)
      list(APPEND labels sanitized)
    endif()
    add_test(NAME mpi.${name}.np${np}
             COMMAND ${HVI_MPIEXEC} ${MPIEXEC_NUMPROC_FLAG} ${np} $<TARGET_FILE:mpi_${name}>
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(mpi.${name}.np${np} PROPERTIES ENVIRONMENT "${HVI_TEST_ENV}"
                         LABELS "${labels}" TIMEOUT 900 PROCESSORS ${np})
  endforeach()
endforeach()

# Integration tests: scripts that drive the hvi executable (exit codes, messages, files). A script
# takes 2 cores unless it declares fewer in a line "# processors: 1" (it runs one process at a time),
# so that ctest can run two such scripts at once.
file(GLOB HVI_INTEGRATION_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/integration/*.sh)
foreach(script ${HVI_INTEGRATION_SCRIPTS})
  get_filename_component(name ${script} NAME_WE)
  file(STRINGS ${script} processors_line REGEX "^# processors:")
  string(REGEX REPLACE "^# processors:[ ]*" "" processors "${processors_line}")
  if(NOT processors)
    set(processors 2)
  endif()
  add_test(NAME integration.${name}
           COMMAND bash ${script} $<TARGET_FILE:hvi> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work_${name}
                   ${MPIEXEC_EXECUTABLE})
  set_tests_properties(integration.${name} PROPERTIES ENVIRONMENT "${HVI_TEST_ENV}"
                       LABELS integration TIMEOUT 1200 PROCESSORS ${processors})
endforeach()

add_subdirectory(bench)
