# pb_scenes: scene composition (table-top and street), stable resting poses, GL-free ground truth.
# Its own library (above pb_datasets; ground truth ray casts with datasets/raycast): only the families
# that compose scenes link it.
add_library(pb_scenes STATIC
  ground_truth.cpp
  placement_internal.cpp
  resting_poses.cpp
  scene_params_json.cpp
  street.cpp
  tabletop.cpp
)
target_link_libraries(pb_scenes PUBLIC pb_datasets PRIVATE pb_pcl TBB::tbb nlohmann_json::nlohmann_json)
