# p15 (Kanezaki et al. 2011): VOSCH estimation for a 4.6k-point cluster (goal < 26 ms on one core) and
# LSM / SVM classification against 63 classes (goal < 0.1 ms for LSM). Run: build/.../p15_vosch_bench
add_executable(p15_vosch_bench vosch_bench.cpp)
target_link_libraries(p15_vosch_bench PRIVATE pb_methods benchmark::benchmark Threads::Threads)
