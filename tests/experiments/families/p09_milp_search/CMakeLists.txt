target_sources(experiments_test PRIVATE
  search_planning_test.cpp
)
