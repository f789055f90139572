target_sources(pb_methods PRIVATE marching_cubes.cpp)
