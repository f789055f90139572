# Paper p09: time-limited object search as a constrained deterministic MDP, MILP.7 and Alg. 1.
target_sources(pb_methods PRIVATE
  dmdp.cpp
  exact_plans.cpp
  formulations.cpp
  iterative.cpp
  lp_solvers.cpp
  p09_planners.cpp
)
target_link_libraries(pb_methods PRIVATE PkgConfig::CBC pb_glpk)
