# p05_manhattan_bench: p05's per-frame stages (normals, the Manhattan variant, constrained ICP, the
# per-label map update) on one 640 x 480 frame of a box room, one core.
add_executable(p05_manhattan_bench p05_manhattan_bench.cpp)
target_link_libraries(p05_manhattan_bench PRIVATE pb_methods pb_bench_main)
