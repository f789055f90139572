# worlds_test: buildings, their exports and occupancy grids (its own executable: links no renderer).
add_executable(worlds_test
  building_test.cpp
  building_export_test.cpp
  occupancy_grid_test.cpp
  routes_test.cpp
)
target_link_libraries(worlds_test PRIVATE pb_worlds nlohmann_json::nlohmann_json yaml-cpp GTest::gtest_main)
gtest_discover_tests(worlds_test DISCOVERY_TIMEOUT 120)
