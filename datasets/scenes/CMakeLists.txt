# pb_scenes: scene composition (table-top and street), stable resting poses, GL-free ground truth.
# Its own library because it ray casts with renderers/raycast: datasets' types stay free of
# renderers (DESIGN.md "Dependencies point one way"); pb_scenes sits above both.
add_library(pb_scenes STATIC
  ground_truth.cpp
  placement_internal.cpp
  resting_poses.cpp
  scene_params_json.cpp
  street.cpp
  tabletop.cpp
)
target_link_libraries(pb_scenes PUBLIC pb_datasets pb_renderers PRIVATE pb_pcl TBB::tbb nlohmann_json::nlohmann_json)
