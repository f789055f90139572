# sequences_test: the TUM RGB-D folder layout (datasets/sequences/tum_folder.h).
add_executable(sequences_test tum_folder_test.cpp)
target_link_libraries(sequences_test PRIVATE pb_sequences opencv_core opencv_imgcodecs GTest::gtest_main)
gtest_discover_tests(sequences_test DISCOVERY_TIMEOUT 120)
