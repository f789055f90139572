target_sources(datasets_test PRIVATE
  mesh_loader_test.cpp
  textured_obj_test.cpp
)
