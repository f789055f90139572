add_executable(renderers_test
  camera_test.cpp
)
target_link_libraries(renderers_test PRIVATE pb_renderers GTest::gtest_main)
gtest_discover_tests(renderers_test DISCOVERY_TIMEOUT 60)
