add_executable(datasets_test
  mesh_test.cpp
  core/atomic_file_test.cpp
  core/camera_test.cpp
  core/data_files_test.cpp
  core/params_codec_test.cpp
  core/sequence_test.cpp
  core/sha256_test.cpp
  procedural/primitives_test.cpp
)
target_link_libraries(datasets_test PRIVATE pb_datasets pb_pcl GTest::gtest_main)
foreach(sub procedural textures mesh_io mesh_folder clouds real bop cache raycast scenes trajectories worlds search_worlds sequences)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
gtest_discover_tests(datasets_test DISCOVERY_TIMEOUT 120)
