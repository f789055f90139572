# Beyond paper p09 (issue 23, experiment 5): the search executed with a camera. The paper's DMDP takes
# the object of a visited viewpoint as identified (Sec. III-B); here each world is rendered as a
# "Worlds" room holding textured "Images" products on stands, every viewpoint is seen in 20 jittered
# renders, the target is found by hue-saturation back-projection and identified by SIFT + Lowe's
# ratio 0.8 + a RANSAC homography with >= 10 inliers, and p(success at v) = identified renders / 20.
# Each planner's deterministic plan is then executed with detection outcomes drawn from those odds:
# found vs planned objects, the "stochastic gap".
id: p09_perception
title: "p09 beyond the paper: plans executed with a rendered SIFT detector (found vs planned objects)"
suite: nightly  # a study beyond the paper's own tables (README, "Three sizes")
task: p09_milp_search
paper:
  citation: "p09 (title and authors not in the extraction): object search under a time limit as a constrained deterministic MDP solved by an iterative MILP (2011)"
  source: "Sec. III-B (deterministic observations); issue 23 experiment 5 (not in the paper)"
stand_in_note: >-
  Nothing of this is in the paper. Ours: the seeded worlds of fig2_solve_time (20 x 20 m, rooms,
  obstacles; grid walls and obstacles rendered as 2.5 m boxes with the Worlds surface textures), one
  procedural cereal-size box with seeded label artwork per candidate object on a 0.7 m stand at a
  seeded yaw, a Kinect-v1 RGB camera (640 x 480) at 1.2 m looking at the product from each
  viewpoint, jittered by 0.1 m / 5 deg / 3 deg (sd); reference views: 8 renders of the product alone
  at 0.6 m. Plans are Alg. 1 (MILP.7 on CBC, binary schedule), greedy and the DP under t_max, each
  executed 1000 times with common draws across planners; the gap's interval is over those
  executions with the worlds held fixed.
seed: 9
mode: perception
objects: [6]
viewpoints: [2]
worlds_per_config: 10
t_max_fractions: [0.35, 0.65, 1.0]
perception: {views_per_viewpoint: 20, width: 640, height: 480}
methods:
  - {name: p09_iterative, label: alg1_binary, params: {schedule: binary, time_limit_s: 30}}
  - {name: p09_greedy}
  - {name: p09_dp, params: {budget: t_max}}
quick:
  objects: [3]
  viewpoints: [1]
  worlds_per_config: 1
  t_max_fractions: [0.7, 1.0]
  perception: {views_per_viewpoint: 4, width: 320, height: 240}
# Size `default` (criterion: README, "Three sizes"): K = 10 worlds (issue 23) take 63 s on 2 cores
# (84 s CPU), over 60 s; halved to 5 worlds (31 s), every planner and t_max kept: 5 x 12 viewpoints x
# 20 renders, 15 plans per planner.
default:
  worlds_per_config: 5
