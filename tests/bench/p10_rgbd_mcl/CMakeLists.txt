# p10_rgbd_mcl_bench: p10's per-frame costs (Eqs. 9-11 update, Algorithms 1 + 2) and depth-only particle
# views of the planes-only floor, one core.
add_executable(p10_rgbd_mcl_bench p10_rgbd_mcl_bench.cpp)
target_link_libraries(p10_rgbd_mcl_bench PRIVATE pb_methods pb_renderers pb_worlds benchmark::benchmark)
