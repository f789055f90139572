target_sources(experiments_test PRIVATE
  p15_synthetic_test.cpp
  p15_families_test.cpp
  p15_descriptor_cache_test.cpp
  p15_own_data_test.cpp
)
