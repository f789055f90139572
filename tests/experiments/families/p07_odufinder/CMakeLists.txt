target_sources(experiments_test PRIVATE
  p07_cluster_purity_test.cpp
  p07_database_test.cpp
  p07_kitchen_test.cpp
  p07_photo_database_test.cpp
  p07_roi_geometry_test.cpp
  p07_shelf_test.cpp
)
