add_executable(evaluators_test
  classification_metrics_test.cpp
  curve_metrics_test.cpp
  detection_metrics_test.cpp
  fppi_metrics_test.cpp
  geometry_metrics_test.cpp
  keypoint_metrics_test.cpp
  localization_metrics_test.cpp
  manhattan_metrics_test.cpp
  normal_metrics_test.cpp
  nearest_neighbor_test.cpp
  paired_tests_test.cpp
  place_recognition_metrics_test.cpp
  pose_metrics_test.cpp
  pose_recall_test.cpp
  retrieval_metrics_test.cpp
  search_metrics_test.cpp
  surface_metrics_test.cpp
  timing_stats_test.cpp
  trajectory_metrics_test.cpp
  vsd_test.cpp
)
target_link_libraries(evaluators_test PRIVATE pb_evaluators pb_datasets GTest::gtest_main)
gtest_discover_tests(evaluators_test DISCOVERY_TIMEOUT 120)
