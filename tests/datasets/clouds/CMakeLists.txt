target_sources(datasets_test PRIVATE
  cloud_loader_test.cpp
  cloud_check_test.cpp
)
