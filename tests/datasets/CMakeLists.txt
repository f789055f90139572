add_executable(datasets_test
  mesh_test.cpp
  procedural/primitives_test.cpp
)
target_link_libraries(datasets_test PRIVATE pb_datasets GTest::gtest_main)
gtest_discover_tests(datasets_test DISCOVERY_TIMEOUT 60)
