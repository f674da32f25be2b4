# Fuzz targets for hvi's parsers (docs/reliability.md "Fuzzing"): libFuzzer with AddressSanitizer and
# UndefinedBehaviorSanitizer, built with clang from the parser sources alone (no PETSc or METIS;
# the HDF5 reader links Debian's parallel libhdf5, which is not instrumented). Every input must end in a result or hvi::InputError: any other exception, a crash, a
# sanitizer report or a hang (-timeout) is a finding. Build and run with scripts/fuzz.sh.
cmake_minimum_required(VERSION 3.20)
project(hvi_fuzz LANGUAGES C CXX)  # C: FindHDF5 compiles a C test
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): cmake -DCMAKE_CXX_COMPILER=clang++")
endif()
find_package(MPI REQUIRED COMPONENTS CXX)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)

set(HVI_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
file(GLOB DECK_SOURCES ${HVI_ROOT}/src/deck/*.cpp)
set(PARSER_SOURCES ${DECK_SOURCES} ${HVI_ROOT}/src/core/error.cpp
    ${HVI_ROOT}/src/geometry/mesh_import_gmsh.cpp ${HVI_ROOT}/src/geometry/mesh_import_lsdyna.cpp
    ${HVI_ROOT}/src/geometry/mesh_import_text.cpp ${HVI_ROOT}/src/geometry/hex_mesh_quality.cpp
    ${HVI_ROOT}/src/analysis/point_cloud_csv.cpp ${HVI_ROOT}/src/core/field_table.cpp
    ${HVI_ROOT}/src/convert/keyword_file.cpp ${HVI_ROOT}/src/convert/keyword_cards.cpp
    ${HVI_ROOT}/src/convert/gather_keywords.cpp ${HVI_ROOT}/src/convert/material_toml.cpp
    ${HVI_ROOT}/src/convert/write_deck.cpp)
set(FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g -O1)

add_library(hvi_parsers STATIC ${PARSER_SOURCES})
target_include_directories(hvi_parsers PUBLIC ${HVI_ROOT}/include ${HVI_ROOT}/src/geometry ${HVI_ROOT}/src/analysis)
target_compile_definitions(hvi_parsers PUBLIC HVI_VERSION="fuzz" HVI_INSTALL_DECKS="${HVI_ROOT}/decks"
                           HVI_SOURCE_DIR="${HVI_ROOT}")
target_compile_options(hvi_parsers PUBLIC ${FUZZ_FLAGS})
target_link_libraries(hvi_parsers PUBLIC MPI::MPI_CXX)

# The HDF5 field-output reader of hvi fragments, apart: only it needs libhdf5.
add_library(hvi_h5_reader STATIC ${HVI_ROOT}/src/analysis/point_cloud_h5.cpp ${HVI_ROOT}/src/analysis/global_median.cpp
            ${HVI_ROOT}/src/io/h5file.cpp)
target_include_directories(hvi_h5_reader SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(hvi_h5_reader PUBLIC hvi_parsers ${HDF5_C_LIBRARIES})

foreach(target deck material_file mesh_gmsh mesh_lsdyna keyword_deck points_csv points_h5)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE hvi_parsers)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
target_link_libraries(fuzz_points_h5 PRIVATE hvi_h5_reader)
