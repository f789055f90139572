# Paper p09 Theorem 1 and Sec. IV: the simplified MILP.7 (binary occupation measures) against [13]'s
# LP.2 + Eq. 4 + Eq. 6 (continuous x, binary Delta, big-M X = 1) on the same models, and the plain LP
# (LP.2 + Eq. 4), whose policy the paper says becomes stochastic.
id: p09_formulations
title: "p09 Theorem 1: MILP.7 vs [13]'s MILP vs LP.2 + Eq. 4 on the same models"
task: p09_milp_search
paper:
  citation: "p09 (title and authors not in the extraction): object search under a time limit as a constrained deterministic MDP solved by an iterative MILP (2011)"
  source: "Sec. IV, Theorem 1"
stand_in_note: >-
  No formulation comparison is printed in the paper. Ours: the worlds of fig2_solve_time (n = 6, m = 1-2),
  all three programs built over the same reachable DMDP; MILPs solved by CBC 2.10 (one core, capped), the
  LP by GLPK's simplex.
seed: 9
mode: formulations
objects: [6]
viewpoints: [1, 2]
worlds_per_config: 5
methods:
  - {name: p09_milp7_cbc, params: {time_limit_s: 30}}
  - {name: p09_milp13_cbc, params: {time_limit_s: 30}}
  - {name: p09_lp}
  - {name: p09_dp}
quick:
  objects: [4]
  viewpoints: [1]
  worlds_per_config: 2
default:
  worlds_per_config: 2
