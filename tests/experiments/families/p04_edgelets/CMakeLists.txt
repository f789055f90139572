target_sources(experiments_test PRIVATE
  p04_detection_test.cpp
)
