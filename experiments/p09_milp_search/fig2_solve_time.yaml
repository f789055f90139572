# Paper p09 Fig. 2 ("MILP solving time"): MILP.7 solve time against the constraint R_min for models with
# 6 and 7 candidate objects and different numbers of viewpoints. The paper prints no numbers (CPLEX,
# default options, hardware not given); it states that solving is fast at R_min = 1 and R_min = 7 (7
# objects) and "increases dramatically" in between, worst at R_min = 4 (6 candidates) and 5 (7).
# Ours: CBC 2.10 and GLPK 5.0 as CPLEX substitutes, one core each, a cap per solve (a solve that hits
# it is a time_limit row with its incumbent and gap). Every optimum is checked against the DP.
id: p09_fig2_solve_time
title: "p09 Fig. 2: MILP.7 solve time vs R_min, 6 and 7 candidate objects, m = 1-5 viewpoints each"
task: p09_milp_search
paper:
  citation: "p09 (title and authors not in the extraction): object search under a time limit as a constrained deterministic MDP solved by an iterative MILP (2011)"
  source: "Fig. 2, Sec. V"
stand_in_note: >-
  The paper's planning models (maps, viewpoints, distances, speed, recognition time) are not described.
  Ours: seeded 20 x 20 m worlds on a 10 cm grid with 2 x 2 rooms and 8 obstacles, n objects >= 2 m
  apart, m viewpoints per object at 0.6-1.5 m, travel along 8-connected grid paths at 0.5 m/s, t_rec =
  5 s, K worlds per (n, m). CPLEX is replaced by CBC 2.10.8 and GLPK 5.0, each single-threaded with a
  cap per solve. Only the shape of the curve over R_min can be compared.
seed: 9
mode: solve_time
objects: [6, 7]
viewpoints: [1, 2, 3, 4, 5]
worlds_per_config: 10
methods:
  - {name: p09_milp7_cbc, params: {time_limit_s: 120, lp_relaxation: true}}
  - {name: p09_milp7_glpk, params: {time_limit_s: 120, lp_relaxation: true}}
  - {name: p09_dp}
quick:
  objects: [6]
  viewpoints: [1, 2]
  worlds_per_config: 2
  methods:
    - {name: p09_milp7_cbc, params: {time_limit_s: 10, lp_relaxation: true}}
    - {name: p09_milp7_glpk, params: {time_limit_s: 10, lp_relaxation: true}}
    - {name: p09_dp}
# Size `default`: an exception to README "Three sizes" (which keeps every sweep value and cuts samples):
# it drops the sweep values m = 3, 4, 5. Even at the fewest samples, K = 1 world per (n, m), with a 10 s
# cap, the full sweep took 393 s on 2 cores (2026-12-24, under the build lock, 65 trials; solver time
# per world: m = 3 102 s, m = 4 194 s, m = 5 383 s over n = 6 and 7, 16 of the 130 solves capped),
# so m = 1-3 alone would need 141 s of solver time (~70 s on 2 cores). So m <= 2 with K = 2 worlds and
# the 10 s cap: 42 CPU-s, and p09's three default-suite files 91 CPU-s, inside p09's share (110 CPU-s,
# README "Three sizes"), so no sample is cut; m = 3-5 run at full size only.
default:
  viewpoints: [1, 2]
  worlds_per_config: 2
  methods:
    - {name: p09_milp7_cbc, params: {time_limit_s: 10, lp_relaxation: true}}
    - {name: p09_milp7_glpk, params: {time_limit_s: 10, lp_relaxation: true}}
    - {name: p09_dp}
