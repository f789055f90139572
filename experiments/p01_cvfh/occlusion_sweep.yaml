# Paper p01's central claim (Sec. III-A): CVFH tolerates missing parts of the object (occlusion,
# segmentation, sensor artifacts) where VFH does not. Recognition rate of an occluded target as its
# visible fraction falls from 100% to 40%, CVFH vs VFH (N = 10).
id: p01_occlusion_sweep
title: "p01: recognition rate vs visible fraction of the target (CVFH vs VFH; N = 10)"
task: p01_tabletop_recognition
paper:
  citation: "A. Aldoma, M. Vincze, R. B. Rusu: 0-Order Affordances through CAD-Model Recognition and 6DOF Pose Estimation (2011)"
  source: "Sec. III-A claim (no figure in the paper)"
stand_in_note: >-
  The paper states the claim without a figure. Scenes as in table1.yaml (procedural stand-ins,
  Kinect v1 noise); the target (object 0) has 1 occluder placed between it and the camera and
  a scene is accepted only when the target's visible fraction (ray-cast at 320x240) lies in the
  bin; only the target is scored. Visible fraction counts pixels hidden by other objects (not self-occlusion). Each bin holds 15 scenes: rates have wide intervals (see the recognition table for the pooled ones).
  Every object of a scene lies wholly inside the image (all sampled model points) with >=
  min_cluster_points visible pixels, else the scene is redrawn (up to 40 draws, models reshuffled
  every 8; the table top is 0.7 x 0.5 m, small enough for every object on it to fit in the image).
  Counting: the denominator is the objects in view (every object of an accepted draw); an object with
  fewer than min_cluster_points points above the table plane is reported as not segmentable (its own
  column) and stays in the denominator as a failure; objects out of view (only if no draw had all in
  view) are counted apart, outside the denominator.
seed: 3
dataset:
  kind: procedural
  categories: [cylinder, ball, book, open_box, mug, bowl]
  variant: 0
scenes:
  visible_fraction_bins: [[0.9, 1.0], [0.8, 0.9], [0.7, 0.8], [0.6, 0.7], [0.5, 0.6], [0.4, 0.5]]
  scenes_per_bin: 15
  min_objects: 2
  max_objects: 3
  num_occluders: 1
  occluder_max_gap_m: 0.08
  min_gap_m: 0.03
  # 0.7 x 0.5 m table (a small table or desk; the paper gives no size): with the camera looking at
  # object 0, a 1.2 x 0.8 m table puts other objects outside the image. Every object of a scene must
  # lie wholly inside the image with >= min_cluster_points visible pixels, else the scene is redrawn.
  table_size_x_m: 0.7
  table_size_y_m: 0.5
  min_in_frame_fraction: 1.0
  upright: false
  max_scene_attempts: 300
train_views: {kind: icosahedron_vertices, level: 1, radius_m: 1.0}
camera: {width: 640, height: 480}
noise: {model: kinect}
segmentation: {plane_distance_m: 0.01, cluster_tolerance_m: 0.02, min_cluster_points: 150}
evaluation: {correct_mssd_fraction: 0.1}
# p01 method helper's pipelines (methods/p01_cvfh): N = num_candidates post-processed (CRH roll + ICP,
# ranked by ICP inliers).
methods:
  - {name: p01_cvfh, label: cvfh_n10, params: {num_candidates: 10}}
  - {name: p01_vfh, label: vfh_n10, params: {num_candidates: 10}}
  # p01_our_cvfh: PCL OUR-CVFH through the same pipeline (head-to-head row, no paper number).
  - {name: p01_our_cvfh, label: our_cvfh_n10, params: {num_candidates: 10}}
  # p01_esf is in table1.yaml only: measured on a table1 run, one ESF recognition (N = 10)
  # costs ~2.5x a CVFH one (12.9 s vs 4.6 s median wall, loaded machine), more than the sweep's
  # nightly budget allows on top of CVFH and VFH.
quick:
  scenes: {visible_fraction_bins: [[0.8, 1.0], [0.4, 0.8]], scenes_per_bin: 1, max_objects: 2, max_scene_attempts: 100}
  train_views: {level: 0}
  camera: {width: 320, height: 240}
  segmentation: {min_cluster_points: 40}
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): the claim's
# methods only (OUR-CVFH, a head-to-head row without a paper number, runs at size full), and 7 of the 15
# scenes per visibility bin (15 halved, rounded down), every bin kept: 42 targets per method pooled over
# the 6 bins, 95 % Wilson half-width <= 14.5 points (the floor: 6 per bin would pool 36). With
# OUR-CVFH it measured 129 CPU-s at --threads 2.
default:
  scenes: {scenes_per_bin: 7}
  methods:
    - {name: p01_cvfh, label: cvfh_n10, params: {num_candidates: 10}}
    - {name: p01_vfh, label: vfh_n10, params: {num_candidates: 10}}
