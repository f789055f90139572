target_sources(datasets_test PRIVATE
  bad_texture_test.cpp
  mesh_loader_test.cpp
  ply_ascii_test.cpp
  textured_obj_test.cpp
)
