target_sources(experiments_test PRIVATE
  p07_database_test.cpp
  p07_shelf_test.cpp
)
