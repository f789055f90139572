# p09_milp_search_bench: the issue 23 speed goals on one core (n = 7, m = 5): travel matrix, MILP.7
# build, DP, MILP.7 solves per R_min, Alg. 1 solve counts.
add_executable(p09_milp_search_bench p09_milp_search_bench.cpp)
target_link_libraries(p09_milp_search_bench PRIVATE pb_methods pb_search_worlds benchmark::benchmark)
