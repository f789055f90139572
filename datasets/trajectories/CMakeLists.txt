# pb_trajectories: timed poses, TUM RGB-D trajectory files, the odometry motion model. Eigen only.
add_library(pb_trajectories STATIC
  odometry_model.cpp
  visual_odometry_model.cpp
  tum_io.cpp
)
target_link_libraries(pb_trajectories PUBLIC pb_core)
