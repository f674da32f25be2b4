cmake_minimum_required(VERSION 3.25)
project(hvi VERSION 0.1.0 LANGUAGES C CXX)

# hvi: an MPI-parallel explicit hydrocode (SPH + hexahedral FE) for high-velocity impact.
# Every dependency is a Debian 12 package; scripts/install-deps.sh installs them.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HVI_NATIVE "Tune for the build machine's CPU (-march=native)" ON)
option(HVI_BUILD_TESTS "Build the test suite and benchmarks" ON)
option(HVI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize.sh)" OFF)

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "hvi needs a parallel HDF5 (Debian: libhdf5-openmpi-dev)")
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
# zlib: the deflate stream of the radiographs' PNG files (io/png.cpp).
find_package(ZLIB REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# FMA contraction and errno-free sqrt: faster pair loops, still IEEE results that do not depend on
# the rank count (the same binary computes every pair the same way).
add_compile_options(-ffp-contract=fast -fno-math-errno)
# GCC's loop distribution (on at -O3) gets a loop wrong that fills two count arrays and their
# prefix sums in one pass (Debian 12's g++ 12.2.0: the displacements of an MPI_Alltoallv came out
# 0). tests/unit/compiler_loop_distribution_test.cpp holds the loop and fails without this.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-tree-loop-distribution)
endif()
if(HVI_NATIVE)
  add_compile_options(-march=native)
endif()
# Every error stops the run (no recovery), so a test fails on the first report; frame pointers keep
# the reports' stacks readable at -O1.
if(HVI_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The library: every layer under src/ (docs/design.md). app/main.cpp is the executable only.
file(GLOB_RECURSE HVI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
list(FILTER HVI_SOURCES EXCLUDE REGEX ".*/src/app/main\\.cpp$")
# Static unless BUILD_SHARED_LIBS is on: scripts/sanitize.sh builds it shared, so that its 33 test
# executables do not each link a copy of the instrumented library.
add_library(hvi_lib ${HVI_SOURCES})
target_include_directories(hvi_lib PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${METIS_INCLUDE_DIR})
target_include_directories(hvi_lib SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_compile_definitions(hvi_lib PUBLIC HVI_VERSION="${PROJECT_VERSION}"
                                         HVI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                         HVI_INSTALL_DECKS="${CMAKE_INSTALL_PREFIX}/share/hvi/decks")
target_link_libraries(hvi_lib PUBLIC MPI::MPI_CXX PkgConfig::PETSC ${HDF5_C_LIBRARIES}
                                     Eigen3::Eigen tomlplusplus::tomlplusplus ${METIS_LIBRARY} ZLIB::ZLIB)

add_executable(hvi src/app/main.cpp)
target_link_libraries(hvi PRIVATE hvi_lib)
install(TARGETS hvi RUNTIME DESTINATION bin)
install(DIRECTORY decks/ DESTINATION share/hvi/decks)

if(HVI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
