# pb_datasets: data model, procedural CAD library, mesh/cloud I/O, scenes, BOP I/O, cache, real-data loaders.
add_library(pb_datasets STATIC
  mesh.cpp
  procedural/primitives.cpp
)
target_link_libraries(pb_datasets PUBLIC pb_options)
