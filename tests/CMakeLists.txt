# Tests mirror the source tree: one executable per module keeps link time low on 2 cores.
# Sub-folders add their sources to the module's executable with target_sources().
# Unity build: each test executable compiles its sources in batches of PB_TEST_UNITY_BATCH files, so
# gtest, Eigen, PCL and nlohmann/json are parsed once per batch instead of once per file (tests are
# parse-bound: -O0 compiles them no faster than -O3). Helpers in a test file's anonymous namespace
# must therefore have names unique within the executable.
set(PB_TEST_UNITY_BATCH 8 CACHE STRING "Source files per unity translation unit of a test executable (0 = off)")
if(PB_TEST_UNITY_BATCH GREATER 0)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE ${PB_TEST_UNITY_BATCH})
endif()
foreach(module datasets renderers methods experiments reports)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
foreach(extra integration peer fuzz bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${extra}/CMakeLists.txt)
    add_subdirectory(${extra})
  endif()
endforeach()

# Every experiment file has a default-size regression baseline (experiments/baselines/README.md).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME experiments_have_baselines
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check_baselines.py ${CMAKE_SOURCE_DIR})

# Any batching of a test executable's sources compiles: no two of its files define the same
# file-scope name (scripts/check_test_unity_names.py reads the unity sources CMake generated).
if(PB_TEST_UNITY_BATCH GREATER 0)
  add_test(NAME test_sources_have_unity_safe_names
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check_test_unity_names.py ${CMAKE_BINARY_DIR})
endif()

# Every project include points down the layers of DESIGN.md's data flow (scripts/check_layers.py).
add_test(NAME includes_point_down_the_layers
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check_layers.py ${CMAKE_SOURCE_DIR})
