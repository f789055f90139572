# search_worlds_test: p09's seeded planning worlds (its own small executable).
add_executable(search_worlds_test
  grid_paths_test.cpp
  search_world_test.cpp
)
target_link_libraries(search_worlds_test PRIVATE pb_search_worlds GTest::gtest_main)
gtest_discover_tests(search_worlds_test DISCOVERY_TIMEOUT 120)
