target_sources(pb_methods PRIVATE gicp_odometry.cpp)
