# pb_methods: task-family interfaces (api/), the explicit registry of built-in methods, baselines and
# one folder per paper. Each top-level folder with a CMakeLists.txt adds its sources with
# target_sources(pb_methods PRIVATE ...) (and its own sub-folders); folders are picked up automatically
# (sorted), so a new paper folder needs no edit here (re-run cmake after adding one).
add_library(pb_methods STATIC
  register_builtin.cpp
  api/active_searcher.cpp
  api/extraction_cache.cpp
  api/input_check.cpp
  api/local_features.cpp
  api/oriented_cloud.cpp
  api/search_planner.cpp
  api/sequence_runs.cpp
  api/serial_kdtree.cpp
)
target_link_libraries(pb_methods PUBLIC pb_options pb_datasets pb_renderers pb_trajectories pb_worlds pb_pcl nlohmann_json::nlohmann_json)
pb_pcl_precompiled_headers(pb_methods)

file(GLOB pb_methods_subdirs LIST_DIRECTORIES false CONFIGURE_DEPENDS
  RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT pb_methods_subdirs)
foreach(sub_file ${pb_methods_subdirs})
  get_filename_component(sub ${sub_file} DIRECTORY)
  add_subdirectory(${sub})
endforeach()
