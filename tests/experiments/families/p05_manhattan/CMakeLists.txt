target_sources(experiments_test PRIVATE
  p05_manhattan_test.cpp
  p05_normals_test.cpp
)
