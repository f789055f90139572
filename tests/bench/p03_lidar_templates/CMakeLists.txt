# p03_lidar_bench: ICP 2D + Eq. 2 against 43 templates per segment (the issue's goal: < 1 s on one
# core), plus the other variants and baselines for Table XII-style relative timings.
add_executable(p03_lidar_bench p03_lidar_bench.cpp)
target_link_libraries(p03_lidar_bench PRIVATE pb_methods benchmark::benchmark Threads::Threads)
