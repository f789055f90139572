# p01's normal radius (not given by the paper) published beside its choice: recognition of CVFH and
# VFH (N = 10) on randomized table-top scenes for normal radii from 10 to 40 mm. The default
# (methods/p01_cvfh/p01_recognizer.h normal_radius_m) is chosen by a criterion that is not this
# table: the smallest mean angular error of the estimated normals against the renderer's true
# camera-frame normals on noisy validation views that are not scenes of any experiment
# (tests/methods/p01_cvfh/p01_settings_validation_test.cpp). This file shows what the choice does to
# recognition; it does not choose it.
id: p01_normal_radius_sweep
title: "p01: recognition vs normal radius (CVFH, VFH, N = 10) on randomized table-top scenes"
suite: nightly  # a study beyond the paper's own tables (README, "Three sizes")
task: p01_tabletop_recognition
paper:
  citation: "A. Aldoma, M. Vincze, R. B. Rusu: 0-Order Affordances through CAD-Model Recognition and 6DOF Pose Estimation (2011)"
  source: "Sec. III-A/B (normals; radius not given), Table I protocol, randomized scenes"
stand_in_note: >-
  As table1_randomized.yaml (procedural stand-ins of the 6 objects, Kinect v1 noise model, 0.7 x 0.5 m
  table, every object in view), with its own scene seed (3) so that its scenes are neither Table I's
  nor table1_randomized's. One method row per (descriptor, normal radius); every other method param
  is the default. The chosen radius is the one the validation criterion picks, whatever this table says.
seed: 3
dataset:
  kind: procedural
  categories: [cylinder, ball, book, open_box, mug, bowl]
  variant: 0
affordance_labels: affordances.json
scenes:
  count: 100
  min_objects: 2
  max_objects: 6
  num_occluders: 1
  occluder_max_gap_m: 0.08
  min_gap_m: 0.03
  table_size_x_m: 0.7
  table_size_y_m: 0.5
  min_in_frame_fraction: 1.0
  upright: false
train_views: {kind: icosahedron_vertices, level: 1, radius_m: 1.0}
camera: {width: 640, height: 480}
noise: {model: kinect}
segmentation: {plane_distance_m: 0.01, cluster_tolerance_m: 0.02, min_cluster_points: 150}
evaluation: {correct_mssd_fraction: 0.1, stable_pose_tolerance_deg: 15}
methods:
  - {name: p01_cvfh, label: cvfh_r10, params: {num_candidates: 10, normal_radius_m: 0.010}}
  - {name: p01_cvfh, label: cvfh_r15, params: {num_candidates: 10, normal_radius_m: 0.015}}
  - {name: p01_cvfh, label: cvfh_r20, params: {num_candidates: 10, normal_radius_m: 0.020}}
  - {name: p01_cvfh, label: cvfh_r25, params: {num_candidates: 10, normal_radius_m: 0.025}}
  - {name: p01_cvfh, label: cvfh_r30, params: {num_candidates: 10, normal_radius_m: 0.030}}
  - {name: p01_cvfh, label: cvfh_r40, params: {num_candidates: 10, normal_radius_m: 0.040}}
  - {name: p01_vfh, label: vfh_r10, params: {num_candidates: 10, normal_radius_m: 0.010}}
  - {name: p01_vfh, label: vfh_r15, params: {num_candidates: 10, normal_radius_m: 0.015}}
  - {name: p01_vfh, label: vfh_r20, params: {num_candidates: 10, normal_radius_m: 0.020}}
  - {name: p01_vfh, label: vfh_r25, params: {num_candidates: 10, normal_radius_m: 0.025}}
  - {name: p01_vfh, label: vfh_r30, params: {num_candidates: 10, normal_radius_m: 0.030}}
  - {name: p01_vfh, label: vfh_r40, params: {num_candidates: 10, normal_radius_m: 0.040}}
quick:
  scenes: {count: 1, max_objects: 2}
  train_views: {level: 0}
  camera: {width: 320, height: 240}
  segmentation: {min_cluster_points: 40}
# Size `default` (criterion: README, "Three sizes"): this file is the exception to the floor of 93 per
# proportion. Twelve methods per scene make ~25 s a scene on 2 cores (13 scenes took 6 min), so the
# floor (~24 scenes, ~94 objects per row) alone would take ~10 min, half the default suite. The
# default run shows the trend on 2 scenes (~8 objects per row, 95 % Wilson half-width ~30 points);
# the figure is the full run's 100 scenes.
default:
  scenes: {count: 2}
