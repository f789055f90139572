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

# Linking: lld when installed (scripts/setup.sh installs it): each executable links PCL, OpenCV,
# VTK and Boost, ~20 s per link with GNU ld. --as-needed keeps only the shared libraries an
# executable uses, which shortens every test process's start-up in the dynamic loader.
option(PB_USE_LLD "Link with lld when it is available" ON)
include(CheckLinkerFlag)
if(PB_USE_LLD)
  check_linker_flag(CXX "-fuse-ld=lld" PB_HAVE_LLD)
  if(PB_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()
add_link_options(LINKER:--as-needed)

# ---- dependencies (Debian 12 packages; scripts/setup.sh installs them) ----
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PCL 1.13 REQUIRED COMPONENTS common io search kdtree features filters segmentation sample_consensus surface registration)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d)  # calib3d: cv::findHomography (p09 perception)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(nanoflann REQUIRED)  # header-only kd-tree of the evaluators (experiments/evaluators/nearest_neighbor.cpp)
find_package(octomap 1.9 REQUIRED)  # occupancy octrees: p05 per-label maps, p10 map size comparison (target octomap)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)  # render cache compression (datasets/cache/view_codec)
# MILP / LP solvers of p09's search planners (methods/p09_milp_search, CPLEX substitutes): COIN-OR CBC
# through its .pc file; GLPK has none.
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
add_library(pb_glpk INTERFACE)
target_include_directories(pb_glpk SYSTEM INTERFACE ${GLPK_INCLUDE_DIR})
target_link_libraries(pb_glpk INTERFACE ${GLPK_LIBRARY})

# PCL exports its flags as plain variables; wrap them once in an interface target that only the
# modules whose sources include PCL headers link (datasets, scenes and renderers PRIVATE; methods
# PUBLIC because its headers expose PCL types). Compile side: PCL's own include folder (Eigen, Boost,
# FLANN and qhull are in the default paths) and PCL's definitions. Link side: PCL_LIBRARIES as
# LINK_ONLY, so the VTK / Qt / OpenNI include folders and QT_* definitions carried by PCL's imported
# targets reach no translation unit (the peer test and render_bench link VTK themselves).
add_library(pb_pcl INTERFACE)
set(pb_pcl_include_dirs ${PCL_INCLUDE_DIRS})
list(FILTER pb_pcl_include_dirs INCLUDE REGEX "pcl-[0-9.]+$|eigen3$")
target_include_directories(pb_pcl SYSTEM INTERFACE ${pb_pcl_include_dirs})
target_compile_definitions(pb_pcl INTERFACE ${PCL_DEFINITIONS})
foreach(lib IN LISTS PCL_LIBRARIES)
  target_link_libraries(pb_pcl INTERFACE $<LINK_ONLY:${lib}>)
endforeach()

# The PCL/Eigen headers nearly every translation unit of a PCL-heavy target includes, precompiled once
# in pb_pcl_pch and reused by every target that calls pb_pcl_precompiled_headers (REUSE_FROM: the
# consumers compile with compatible flags; -Winvalid-pch warns if one does not). Only these four
# headers: measured (CPU s per TU, GCC 12), cvfh.cpp 7.2 without / 4.2 with them; adding
# search/kdtree.h, kdtree_flann.h, normal_3d.h and voxel_grid.h (a 400 MB .gch) saved nothing in the
# TUs that use them and cost ~1.4 s in every TU that does not. Only targets whose sources mostly use
# PCL call it. With ccache, scripts/setup.sh sets the sloppiness ccache needs to cache PCH builds.
if(PB_PRECOMPILED_HEADERS)
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/pb_pcl_pch.cpp
       CONTENT "// Anchor of the shared PCL precompiled header (CMakeLists.txt, pb_pcl_pch).\n")
  add_library(pb_pcl_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/generated/pb_pcl_pch.cpp)
  target_link_libraries(pb_pcl_pch PRIVATE pb_options pb_pcl)
  target_precompile_headers(pb_pcl_pch PRIVATE <Eigen/Core> <Eigen/Geometry> <pcl/point_types.h> <pcl/point_cloud.h>)
endif()
function(pb_pcl_precompiled_headers target)
  if(PB_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} REUSE_FROM pb_pcl_pch)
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
