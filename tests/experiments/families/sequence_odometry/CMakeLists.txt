target_sources(experiments_test PRIVATE
  sequence_odometry_test.cpp
)
