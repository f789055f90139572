# Paper p01 Table I protocol on 200 randomized table-top scenes (2-6 objects each) instead of 8, so
# the CVFH-vs-VFH difference comes with 95% Wilson confidence intervals (31 recognitions cannot
# separate 84% from 68% with confidence).
id: p01_table1_randomized
title: "p01 Table I, randomized: 200 table-top scenes, CVFH vs VFH (N = 5, 10) with 95% Wilson intervals"
suite: nightly  # a study beyond the paper's own tables (README, "Three sizes")
task: p01_tabletop_recognition
paper:
  citation: "A. Aldoma, M. Vincze, R. B. Rusu: 0-Order Affordances through CAD-Model Recognition and 6DOF Pose Estimation (2011)"
  source: "Table I (protocol), randomized scenes"
  published:
    - {quantity: "Table I, CVFH N=5, total", value: 83.9, unit: "%", metric: "recognition_pct/cvfh_n5",
      why: {kind: open, text: "not established. Known at full size (200 scenes, 738 objects): the model is right for 85.8 %, a correct pose is among the N hypotheses for 73.2 %, the visual-check score is 76.2 % (at size default, 91 objects: 82.4, 70.3 and 73.6 %); the random scenes put objects on sampled resting faces (face-area weights, drawn before positions are tried; redrawing them with every rejected position had put every book on an edge and cost CVFH N = 10 14 points) that the paper's 8 arranged scenes lack; on those 8 scenes (p01_table1: 22 of 31) the gap is within our interval"}}
    - {quantity: "Table I, CVFH N=10, total", value: 100.0, unit: "%", metric: "recognition_pct/cvfh_n10",
      why: {kind: open, text: "not established. Known at full size (200 scenes, 738 objects): the model is right for 93.6 %, a correct pose is among the N hypotheses for 83.9 %, the visual-check score is 85.9 % (at size default, 91 objects: 94.5, 84.6 and 89.0 %); the random scenes put objects on sampled resting faces (face-area weights, drawn before positions are tried; redrawing them with every rejected position had put every book on an edge and cost CVFH N = 10 14 points) that the paper's 8 arranged scenes lack; on those 8 scenes (p01_table1: 26 of 31, 95 % interval 67-93 %) the paper's 31 of 31 stays outside our interval"}}
    - {quantity: "Table I, VFH N=5, total", value: 67.7, unit: "%", metric: "recognition_pct/vfh_n5"}
    - {quantity: "Table I, VFH N=10, total", value: 77.4, unit: "%", metric: "recognition_pct/vfh_n10"}
  claims:
    - id: cvfh_beats_vfh_n5
      statement: "Sec. V, Table I: CVFH outperforms VFH, recognising more objects (26 vs 21 of 31 at N = 5)"
      higher: {name: "CVFH, N = 5", successes: correct_count/cvfh_n5, n: objects/cvfh_n5}
      than: {name: "VFH, N = 5", successes: correct_count/vfh_n5, n: objects/vfh_n5}
    - id: cvfh_beats_vfh_n10
      statement: "Sec. V, Table I: CVFH outperforms VFH, recognising more objects (31 vs 24 of 31 at N = 10)"
      higher: {name: "CVFH, N = 10", successes: correct_count/cvfh_n10, n: objects/cvfh_n10}
      than: {name: "VFH, N = 10", successes: correct_count/vfh_n10, n: objects/vfh_n10}
stand_in_note: >-
  As table1.yaml (procedural stand-ins of the 6 objects, Kinect v1 noise model, MSSD <= 0.1 x
  diameter as the correctness criterion), but 200 scenes whose object count is uniform in [2, 6]
  (about 750 objects); the recognition table gives the Wilson 95% interval of every rate. Measured:
  the 200 scenes (762 objects x 4 methods) take 1200-1250 s of CPU in all (0.4 s per object and
  method, training and rendering included): ~10 min on 2 idle cores.
  Every object of a scene lies wholly inside the image (all sampled model points) with >=
  min_cluster_points visible pixels, else the scene is redrawn (up to 40 draws, models reshuffled
  every 8; the table top is 0.7 x 0.5 m, small enough for every object on it to fit in the image).
  A draw whose objects fit the table in none of the 40 draws is drawn with one object fewer (4 of the
  200 scenes: 6 objects drawn, 5 placed; their rows say so).
  Counting: the denominator is the objects in view (every object of an accepted draw); an object with
  fewer than min_cluster_points points above the table plane is reported as not segmentable (its own
  column) and stays in the denominator as a failure; objects out of view (only if no draw had all in
  view) are counted apart, outside the denominator.
seed: 2
dataset:
  kind: procedural
  categories: [cylinder, ball, book, open_box, mug, bowl]
  variant: 0
affordance_labels: affordances.json
scenes:
  count: 200
  min_objects: 2
  max_objects: 6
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
train_views: {kind: icosahedron_vertices, level: 1, radius_m: 1.0}
camera: {width: 640, height: 480}
noise: {model: kinect}
segmentation: {plane_distance_m: 0.01, cluster_tolerance_m: 0.02, min_cluster_points: 150}
evaluation: {correct_mssd_fraction: 0.1, stable_pose_tolerance_deg: 15}
# p01 method helper's pipelines (methods/p01_cvfh): N = num_candidates post-processed (CRH roll + ICP,
# ranked by ICP inliers).
methods:
  - {name: p01_cvfh, label: cvfh_n5, params: {num_candidates: 5}}
  - {name: p01_cvfh, label: cvfh_n10, params: {num_candidates: 10}}
  - {name: p01_vfh, label: vfh_n5, params: {num_candidates: 5}}
  - {name: p01_vfh, label: vfh_n10, params: {num_candidates: 10}}
quick:
  scenes: {count: 1, max_objects: 2}
  train_views: {level: 0}
  camera: {width: 320, height: 240}
  segmentation: {min_cluster_points: 40}
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): 25 of the
# 200 scenes (the third halving: 2-6 objects per scene, ~100 objects per method, 95 % Wilson half-width
# ~9.8 points; a fourth halving, ~48 objects, would fall below the floor of 93).
default:
  scenes: {count: 25}
