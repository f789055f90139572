target_sources(experiments_test PRIVATE
  p04_clusters_test.cpp
  p04_detection_test.cpp
  p04_timing_family_test.cpp
  p04_timing_test.cpp
)
