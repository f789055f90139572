target_sources(experiments_test PRIVATE
  p10_map_test.cpp
  p10_rgbd_mcl_test.cpp
)
