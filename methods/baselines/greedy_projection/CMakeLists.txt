target_sources(pb_methods PRIVATE greedy_projection.cpp)
