# Scene composition (table-top and street), stable resting poses, GL-free ground truth.
# Note: these sources ray cast with renderers/raycast, so pb_datasets links pb_renderers here, a
# dependency cycle between two static libraries (CMake supports it; see the report of build-sensors).
target_sources(pb_datasets PRIVATE
  ground_truth.cpp
  placement_internal.cpp
  resting_poses.cpp
  scene_params_json.cpp
  street.cpp
  tabletop.cpp
)
target_link_libraries(pb_datasets PUBLIC pb_renderers PRIVATE TBB::tbb nlohmann_json::nlohmann_json)
