target_sources(experiments_test PRIVATE
  p05_manhattan_test.cpp
)
