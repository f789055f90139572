# pb_worlds: procedural indoor buildings (layout, planar structure, furniture and objects), their
# exports (mesh, JSON, map_server occupancy grids, planes-only model) and routes through them.
# Above pb_scenes (objects are placed with the table-top composer); no PCL headers.
add_library(pb_worlds STATIC
  building.cpp
  building_export.cpp
  building_params.cpp
  building_params_io.cpp
  ajar_doors.cpp
  clutter_boxes.cpp
  dominant_frame.cpp
  furnish.cpp
  layout.cpp
  map_server_reader.cpp
  occupancy_grid.cpp
  path_planner.cpp
  route_lighting.cpp
  routes.cpp
  structure.cpp
  surface_textures.cpp
)
target_link_libraries(pb_worlds PUBLIC pb_scenes pb_trajectories PRIVATE nlohmann_json::nlohmann_json yaml-cpp)
