# Procedural CAD library (primitives.cpp is listed by the parent CMakeLists.txt).
target_sources(pb_datasets PRIVATE
  builders.cpp
  cad_library.cpp
  cad_tools.cpp
  mesh_ops.cpp
)
