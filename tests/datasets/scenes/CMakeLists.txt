target_sources(datasets_test PRIVATE
  resting_poses_test.cpp
  scene_params_json_test.cpp
  scenes_test.cpp
  textured_tabletop_test.cpp
)
target_link_libraries(datasets_test PRIVATE pb_scenes)
# The street-scene tests scan their scenes with the LIDAR model (renderers/sensors).
target_link_libraries(datasets_test PRIVATE pb_renderers)
