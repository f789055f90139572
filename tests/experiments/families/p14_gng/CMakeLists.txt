target_sources(experiments_test PRIVATE
  surface_reconstruction_test.cpp
)
