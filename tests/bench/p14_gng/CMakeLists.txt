# p14_gng_bench: the modified GNG (and Fritzke's) on a 1000-point cloud, one core.
add_executable(p14_gng_bench p14_gng_bench.cpp)
target_link_libraries(p14_gng_bench PRIVATE pb_methods benchmark::benchmark)
