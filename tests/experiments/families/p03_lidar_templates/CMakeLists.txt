target_sources(experiments_test PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/lidar_segments_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/p03_lidar_family_test.cpp
)
