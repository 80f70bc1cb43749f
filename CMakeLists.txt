cmake_minimum_required(VERSION 3.25)
# C as well as C++: VTK, pulled in by PCL, warns about MPI without C.
project(traitbench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -O2, never -march=native / -mavx: Debian's PCL is built without them and
# Eigen alignment then differs between our code and the library (MLS crashes).
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(TRAITBENCH_BUILD_TESTS "Build the tests" ON)
option(TRAITBENCH_BUILD_BENCHMARKS "Build the Google Benchmarks" ON)
option(TRAITBENCH_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)

# Order matters: Eigen before PCL (PCL's own Eigen lookup leaves no
# Eigen3::Eigen target); OpenMesh by its CONFIG (CGAL ships a FindOpenMesh
# module that would shadow it).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(TBB REQUIRED)
find_package(nanoflann REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common io kdtree search features surface filters segmentation registration)
find_package(CGAL 5.5 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
find_package(PNG REQUIRED)
find_package(embree 3 REQUIRED)

# Compiler flags for our own targets only (not for the libraries' headers).
add_library(tb_warnings INTERFACE)
target_compile_options(tb_warnings INTERFACE -Wall -Wextra -Wno-unused-parameter)

# A small helper: every library target sees the repository root as include
# root, so headers are included as "core/sample.hpp", "methods/method.hpp".
include(cmake/tb_embed.cmake)

function(tb_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE tb_warnings)
endfunction()

# PCL's include directories and definitions, for the few sources that use PCL.
# Kept out of widely included headers (performance.md: 10-40 s per unit).
add_library(tb_pcl INTERFACE)
target_include_directories(tb_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
target_compile_definitions(tb_pcl INTERFACE ${PCL_DEFINITIONS})
target_link_libraries(tb_pcl INTERFACE ${PCL_LIBRARIES})

add_subdirectory(core)
add_subdirectory(datasets)
add_subdirectory(methods)
add_subdirectory(synthetic)
# report.html's chart library, compiled in (third_party/vega/README.md).
add_subdirectory(third_party/vega)
add_subdirectory(harness)

if(TRAITBENCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
