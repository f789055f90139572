# Paper p09 tests (DMDP, formulations and solvers against the DP and the exhaustive oracle, Alg. 1, greedy).
target_sources(methods_test PRIVATE
  dmdp_test.cpp
  formulations_test.cpp
  iterative_test.cpp
  p09_test_problems.cpp
)
