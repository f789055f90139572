# pb_search_worlds: seeded planning worlds for time-limited object search (p09): occupancy grid with
# rooms and obstacles, objects, viewpoints, grid travel times.
add_library(pb_search_worlds STATIC
  grid_paths.cpp
  search_world.cpp
)
target_link_libraries(pb_search_worlds PUBLIC pb_worlds)
