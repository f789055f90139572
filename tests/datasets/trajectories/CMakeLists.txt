# trajectories_test: TUM trajectory files and the odometry motion model (Eigen only, links pb_core).
add_executable(trajectories_test
  odometry_model_test.cpp
  visual_odometry_model_test.cpp
  tum_io_test.cpp
)
target_link_libraries(trajectories_test PRIVATE pb_trajectories GTest::gtest_main)
gtest_discover_tests(trajectories_test DISCOVERY_TIMEOUT 120)
