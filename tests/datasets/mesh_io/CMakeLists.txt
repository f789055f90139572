target_sources(datasets_test PRIVATE
  mesh_loader_test.cpp
  ply_ascii_test.cpp
  textured_obj_test.cpp
)
