# Issue 14 sanity experiment: the sequence_odometry family (an OdometryEstimator over rendered
# building sequences; ATE, RPE, seconds per frame, trajectory files and plots).
target_sources(pb_experiments PRIVATE
  odometry_aggregate.cpp
  odometry_params.cpp
  odometry_plot.cpp
  sequence_odometry.cpp
)
