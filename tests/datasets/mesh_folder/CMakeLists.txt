target_sources(datasets_test PRIVATE
  mesh_folder_test.cpp
)
