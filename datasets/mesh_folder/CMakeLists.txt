# A folder of the user's own meshes (plus an optional models.yaml sidecar) as CAD models.
target_sources(pb_datasets PRIVATE
  mesh_folder.cpp
  sidecar_annotations.cpp
)
target_link_libraries(pb_datasets PRIVATE yaml-cpp)
