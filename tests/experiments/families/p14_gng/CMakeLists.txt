target_sources(experiments_test PRIVATE
  surface_metrics_test.cpp
  surface_reconstruction_test.cpp
)
