# Head-to-head example, p01 recognition family (6-DOF pose): CVFH, VFH and ESF through the same p01
# pipeline (segmentation, N = 10 candidates, CRH roll, ICP) on identical table-top scenes, object by
# object: accuracy (right model and MSSD <= 0.1 diameter) with McNemar's exact test, and the rotation
# and translation errors with the Wilcoxon signed-rank test (Holm over the three pairs). README.md here.
id: h2h_p01_recognition
title: "Head-to-head: CVFH vs VFH vs ESF (p01 pipeline, N = 10) on table-top scenes"
suite: nightly  # a head-to-head example, not one of the papers' tables
task: p01_tabletop_recognition
paper:
  citation: "A. Aldoma, M. Vincze, R. B. Rusu: 0-Order Affordances through CAD-Model Recognition and 6DOF Pose Estimation (2011), methods only"
  source: "Head-to-head"
stand_in_note: >-
  The scenes of p01_table1 (procedural CAD stand-ins, variant 0, dropped on stable faces with one
  occluder, OSMesa at 640x480, Kinect v1 noise), with more objects per scene so that the paired tests
  have some power: 40 objects in 8 scenes. Every method sees the same segmented clusters. Errors are
  those of the estimated pose against the true one, under the model's symmetries.
seed: 1
dataset:
  kind: procedural
  categories: [cylinder, ball, book, open_box, mug, bowl]
  variant: 0
scenes:
  objects_per_scene: [5, 5, 5, 5, 5, 5, 5, 5]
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
  - {name: p01_cvfh, label: cvfh_n10, params: {num_candidates: 10}}
  - {name: p01_vfh, label: vfh_n10, params: {num_candidates: 10}}
  - {name: p01_esf, label: esf_n10, params: {num_candidates: 10}}
head_to_head:
  correct: correct
  errors: [rot_err_deg, trans_err_mm]
  class: category
quick:
  scenes:
    objects_per_scene: [3, 3]
  train_views: {level: 0}
  camera: {width: 320, height: 240}
  segmentation: {min_cluster_points: 40}
# Size `default` (scripts/run.sh): as written (8 scenes, 40 objects).
default: {}
