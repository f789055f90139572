# experiments_test: spec parsing and runner mechanics (plus evaluators_test from its own folder).
add_subdirectory(evaluators)

add_executable(experiments_test
  spec/config_node_test.cpp
  spec/experiment_spec_test.cpp
  runner/runner_test.cpp
  runner/progress_test.cpp
  families/classification_test.cpp
  families/render_check_test.cpp
)
target_link_libraries(experiments_test PRIVATE pb_experiments GTest::gtest_main)
gtest_discover_tests(experiments_test DISCOVERY_TIMEOUT 120)
