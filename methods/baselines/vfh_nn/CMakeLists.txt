target_sources(pb_methods PRIVATE vfh_nn.cpp)
