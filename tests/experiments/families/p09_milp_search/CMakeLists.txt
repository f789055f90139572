target_sources(experiments_test PRIVATE
  search_perception_test.cpp
  search_planning_test.cpp
)
