# Paper p09 Fig. 3 ("Policy execution for different constraint values R_min"): the routes MILP.7 gives
# for R_min = 1..6 on one 6-object model, drawn on the map (a colour per object, a circle per viewpoint).
id: p09_fig3_policies
title: "p09 Fig. 3: MILP.7 routes for R_min = 1-6 on one 6-object world"
task: p09_milp_search
paper:
  citation: "p09 (title and authors not in the extraction): object search under a time limit as a constrained deterministic MDP solved by an iterative MILP (2011)"
  source: "Fig. 3"
stand_in_note: >-
  The paper's map is not given. Ours: one seeded 20 x 20 m world (rooms, obstacles), 6 objects with 3
  viewpoints each, grid travel at 0.5 m/s, t_rec = 5 s; routes drawn as straight segments between the
  visited viewpoints. Each model is also written in CPLEX-LP format (artifact lp_file).
seed: 9
mode: policies
objects: [6]
viewpoints: [3]
worlds_per_config: 1
save_lp: true
maps: true
methods:
  - {name: p09_milp7_cbc, params: {time_limit_s: 60}}
quick:
  viewpoints: [2]
default: {}
