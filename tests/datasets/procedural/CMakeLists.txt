# Procedural CAD library tests (primitives_test.cpp is listed by the parent CMakeLists.txt).
target_sources(datasets_test PRIVATE
  builders_test.cpp
  cad_library_test.cpp
)
