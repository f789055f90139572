# perceptbench: finds every dependency once, then one add_subdirectory per module.
cmake_minimum_required(VERSION 3.22)
# C is enabled because VTK 9.1's CMake package (pulled in by PCL) needs MPI::MPI_C.
project(perceptbench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PB_BUILD_TESTS "Build unit, integration and peer tests" ON)
# Benchmarks have no ctest entry: off in the default build, on in scripts/nightly.sh.
option(PB_BUILD_BENCHMARKS "Build Google Benchmark targets (tests/bench)" OFF)
option(PB_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(PB_PRECOMPILED_HEADERS "Precompile the PCL/Eigen headers shared by the PCL-heavy targets" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# ---- dependencies (Debian 12 packages; scripts/setup.sh installs them) ----
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PCL 1.13 REQUIRED COMPONENTS common io search kdtree features filters segmentation sample_consensus surface registration)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# PCL exports its flags as plain variables; wrap them once in an interface target.
add_library(pb_pcl INTERFACE)
target_include_directories(pb_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
target_link_libraries(pb_pcl INTERFACE ${PCL_LIBRARIES})
target_compile_definitions(pb_pcl INTERFACE ${PCL_DEFINITIONS})

# The PCL/Eigen headers most translation units of a PCL-heavy target include, precompiled once per
# target (pcl/point_types.h + search/kdtree.h alone are ~4 s of parsing per translation unit). With
# ccache, scripts/setup.sh sets the sloppiness ccache needs to cache PCH builds.
function(pb_pcl_precompiled_headers target)
  if(PB_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} PRIVATE
      <Eigen/Core> <Eigen/Geometry> <pcl/point_types.h> <pcl/point_cloud.h> <pcl/search/kdtree.h>
      <pcl/kdtree/kdtree_flann.h> <pcl/features/normal_3d.h> <pcl/filters/voxel_grid.h>)
  endif()
endfunction()

# Project-wide include root: headers are included as "datasets/mesh.h", "renderers/renderer.h", ...
add_library(pb_options INTERFACE)
target_include_directories(pb_options INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_options(pb_options INTERFACE -Wall -Wextra -Wno-unused-parameter)
target_link_libraries(pb_options INTERFACE Eigen3::Eigen)

# Build provenance recorded in every summary.json.
configure_file(datasets/core/build_info.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.h @ONLY)

add_subdirectory(datasets)
add_subdirectory(renderers)
add_subdirectory(methods)
add_subdirectory(reports)
add_subdirectory(experiments)

if(PB_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
  add_subdirectory(tests)
endif()
