# Paper p01's recognition experiment with real scanned meshes (YCB) as the model set instead of
# the procedural stand-ins: CVFH vs VFH (N = 10) on randomized table-top scenes.
id: p01_ycb_recognition
title: "p01 protocol with YCB meshes as the model set: CVFH vs VFH (N = 10)"
suite: nightly  # a study beyond the paper's own tables (README, "Three sizes")
task: p01_tabletop_recognition
paper:
  citation: "A. Aldoma, M. Vincze, R. B. Rusu: 0-Order Affordances through CAD-Model Recognition and 6DOF Pose Estimation (2011)"
  source: "Table I protocol, other model set"
stand_in_note: >-
  YCB Object and Model Set meshes (Calli et al. 2015; simplified, re-oriented, in
  ../shared/data/ycb) replace the paper's 6 objects: 8 of the 10 (the banana and scissors are too
  flat for a table-top stable pose study). Upright placement (re-oriented meshes stand on +z), no
  symmetries assumed (scanned meshes); Kinect v1 noise model. No affordance labels exist for them.
  Without the data every trial fails with a message naming the missing path.
  Every object of a scene lies wholly inside the image (all sampled model points) with >=
  min_cluster_points visible pixels, else the scene is redrawn (up to 40 draws, models reshuffled
  every 8; the table top is 0.7 x 0.5 m, small enough for every object on it to fit in the image).
  Counting: the denominator is the objects in view (every object of an accepted draw); an object with
  fewer than min_cluster_points points above the table plane is reported as not segmentable (its own
  column) and stays in the denominator as a failure; objects out of view (only if no draw had all in
  view) are counted apart, outside the denominator.
seed: 4
dataset:
  kind: ycb
  objects: [YcbCrackerBox, YcbFoamBrick, YcbGelatinBox, YcbMasterChefCan, YcbMustardBottle, YcbPottedMeatCan, YcbPowerDrill, YcbTomatoSoupCan]
scenes:
  count: 30
  min_objects: 2
  max_objects: 5
  num_occluders: 1
  occluder_max_gap_m: 0.08
  min_gap_m: 0.03
  # 0.7 x 0.5 m table (a small table or desk; the paper gives no size): with the camera looking at
  # object 0, a 1.2 x 0.8 m table puts other objects outside the image. Every object of a scene must
  # lie wholly inside the image with >= min_cluster_points visible pixels, else the scene is redrawn.
  table_size_x_m: 0.7
  table_size_y_m: 0.5
  min_in_frame_fraction: 1.0
  upright: true
train_views: {kind: icosahedron_vertices, level: 1, radius_m: 1.0}
camera: {width: 640, height: 480}
noise: {model: kinect}
segmentation: {plane_distance_m: 0.01, cluster_tolerance_m: 0.02, min_cluster_points: 150}
# p01 method helper's pipelines (methods/p01_cvfh): N = num_candidates post-processed (CRH roll + ICP,
# ranked by ICP inliers).
methods:
  - {name: p01_cvfh, label: cvfh_n10, params: {num_candidates: 10}}
  - {name: p01_vfh, label: vfh_n10, params: {num_candidates: 10}}
quick:
  dataset: {objects: [YcbMustardBottle, YcbTomatoSoupCan, YcbCrackerBox]}
  scenes: {count: 1, max_objects: 2}
  train_views: {level: 0}
  camera: {width: 320, height: 240}
  segmentation: {min_cluster_points: 40}
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): as written (30
# scenes, 104 objects); it runs in under 60 s (README, Measured).
default: {}
