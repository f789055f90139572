# Paper p09 Alg. 1 (iterative MILP, Sec. VI; never run in the paper): R_min = 1, 2, ... until the
# optimal mission time exceeds t_max, with the two orders Sec. VI suggests (start from the top when time
# is plentiful; bisection), against the greedy best-next-viewpoint strategy (Sec. I) and the DP.
id: p09_iterative
title: "p09 Alg. 1 under t_max = 10-120 % of the all-object tour: schedules, greedy, DP"
suite: nightly  # a study beyond the paper's own tables (README, "Three sizes")
task: p09_milp_search
paper:
  citation: "p09 (title and authors not in the extraction): object search under a time limit as a constrained deterministic MDP solved by an iterative MILP (2011)"
  source: "Alg. 1, Sec. I and VI"
stand_in_note: >-
  Alg. 1 is not evaluated in the paper. Ours: the worlds of fig2_solve_time, t_max as a fraction of the
  DP's all-object tour T*(n); Alg. 1 on MILP.7 (CBC, one core, capped) returns the last plan within t_max.
seed: 9
mode: iterative
objects: [6]
viewpoints: [1, 2]
worlds_per_config: 5
t_max_fractions: [0.1, 0.2, 0.35, 0.5, 0.65, 0.8, 1.0, 1.2]
methods:
  - {name: p09_iterative, label: alg1_linear, params: {schedule: linear, time_limit_s: 30}}
  - {name: p09_iterative, label: alg1_top_first, params: {schedule: top_first, time_limit_s: 30}}
  - {name: p09_iterative, label: alg1_binary, params: {schedule: binary, time_limit_s: 30}}
  - {name: p09_greedy}
  - {name: p09_dp, params: {budget: t_max}}
quick:
  objects: [5]
  viewpoints: [1]
  worlds_per_config: 2
  t_max_fractions: [0.2, 0.5, 1.0]
default:
  worlds_per_config: 2
  t_max_fractions: [0.1, 0.35, 0.65, 1.0, 1.2]
