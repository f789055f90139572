target_sources(pb_methods PRIVATE poisson.cpp)
