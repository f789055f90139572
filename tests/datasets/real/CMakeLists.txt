target_sources(datasets_test PRIVATE
  osd_test.cpp
  pcl_test_clouds_test.cpp
)
