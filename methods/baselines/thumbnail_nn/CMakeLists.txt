target_sources(pb_methods PRIVATE thumbnail_nn.cpp)
