# rendered_sequences_test: sequences rendered through a building with the real OSMesa renderer (small
# images), written as TUM folders (its own executable: it links the worlds).
add_executable(rendered_sequences_test rendered_sequence_test.cpp rendered_sequence_look_test.cpp)
target_link_libraries(rendered_sequences_test PRIVATE pb_rendered_sequences pb_sequences opencv_core
  opencv_imgcodecs GTest::gtest_main)
gtest_discover_tests(rendered_sequences_test DISCOVERY_TIMEOUT 120)
