# Shared method code (methods/common/): one vocabulary-tree query of 1000 SIFT-sized descriptors against
# 3500 database images with a k = 10, L = 6 tree (issue 15 goal: < 10 ms on one core). Run:
# build/tests/bench/common/vocabulary_tree_bench (trains one tree per scoring configuration, ~1 min each).
add_executable(vocabulary_tree_bench vocabulary_tree_bench.cpp)
target_link_libraries(vocabulary_tree_bench PRIVATE pb_methods opencv_core benchmark::benchmark Threads::Threads)
# pb_bench_main: main() for benchmarks that render per frame (perceptbench's allocator settings first).
add_library(pb_bench_main STATIC bench_main.cpp)
target_link_libraries(pb_bench_main PUBLIC pb_core benchmark::benchmark)
