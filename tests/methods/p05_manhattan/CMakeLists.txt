# Paper p05 tests (Sec. III: normals, the Manhattan hypotheses and scorers, constrained ICP, label maps).
target_sources(methods_test PRIVATE
  constrained_icp_test.cpp
  manhattan_mapper_test.cpp
  manhattan_msac_test.cpp
  normal_baselines_test.cpp
  normals_test.cpp
)
