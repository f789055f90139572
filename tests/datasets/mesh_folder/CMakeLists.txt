target_sources(datasets_test PRIVATE
  mesh_folder_test.cpp
  sidecar_annotations_test.cpp
)
