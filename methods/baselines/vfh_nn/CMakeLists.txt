target_sources(pb_methods PRIVATE vfh_nn.cpp vfh_nn_pose.cpp)
