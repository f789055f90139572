# pb_evaluators: metrics as pure free functions (classification, 6-DoF pose incl. BOP MSSD/MSPD/VSD,
# geometry, curves, timing, trajectories, retrieval, 2D detection, keypoints, paired tests). Eigen and
# header-only nanoflann (no PCL/OpenCV) so it compiles in seconds.
add_library(pb_evaluators STATIC
  classification_metrics.cpp
  curve_metrics.cpp
  detection_metrics.cpp
  fppi_metrics.cpp
  geometry_metrics.cpp
  keypoint_metrics.cpp
  localization_metrics.cpp
  manhattan_metrics.cpp
  normal_metrics.cpp
  nearest_neighbor.cpp
  paired_tests.cpp
  place_recognition_metrics.cpp
  pose_metrics.cpp
  pose_recall.cpp
  proportion_intervals.cpp
  retrieval_metrics.cpp
  search_metrics.cpp
  search_plan_metrics.cpp
  surface_metrics.cpp
  timing_stats.cpp
  trajectory_metrics.cpp
  vsd.cpp
)
target_link_libraries(pb_evaluators PUBLIC pb_options PRIVATE nanoflann::nanoflann)
