# sequences_test: rendered sequences (real OSMesa, small images) and the TUM RGB-D folder layout (its
# own executable: it links the renderer and the worlds).
add_executable(sequences_test
  rendered_sequence_test.cpp
  tum_folder_test.cpp
)
target_link_libraries(sequences_test PRIVATE pb_sequences opencv_core opencv_imgcodecs GTest::gtest_main)
gtest_discover_tests(sequences_test DISCOVERY_TIMEOUT 120)
