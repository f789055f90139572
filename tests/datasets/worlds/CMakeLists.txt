# worlds_test: buildings, their exports, occupancy grids and routes (its own executable; it links
# pb_renderers for the laser scanner checked against the grid, pb_rendered_sequences for the rendered
# views of the dominant-frame test).
add_executable(worlds_test
  building_test.cpp
  ajar_doors_test.cpp
  clutter_boxes_test.cpp
  dominant_frame_test.cpp
  building_export_test.cpp
  laser_scan_grid_test.cpp
  occupancy_grid_test.cpp
  routes_test.cpp
  building_params_io_test.cpp
  building_textures_test.cpp
  route_revisits_test.cpp
)
target_link_libraries(worlds_test PRIVATE pb_worlds pb_renderers pb_rendered_sequences nlohmann_json::nlohmann_json yaml-cpp GTest::gtest_main)
gtest_discover_tests(worlds_test DISCOVERY_TIMEOUT 120)
