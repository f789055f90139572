# Paper p01 Table I: recognition and pose estimation rates of CVFH and VFH (N = 5 and 10 nearest
# neighbours post-processed) on 8 table-top scenes with 2, 2, 3, 4, 4, 5, 5, 6 objects (31 in all)
# drawn from the paper's 6 objects, plus the hidden 0-order affordances of every correct recognition.
id: p01_table1
title: "p01 Table I: CVFH vs VFH recognition + 6-DOF pose on table-top scenes (N = 5, 10)"
task: p01_tabletop_recognition
paper:
  citation: "A. Aldoma, M. Vincze, R. B. Rusu: 0-Order Affordances through CAD-Model Recognition and 6DOF Pose Estimation (2011)"
  source: "Table I"
  published:
    - {quantity: "Table I, CVFH N=5, total", value: 83.9, unit: "%", metric: "recognition_pct/cvfh_n5", note: "26/31"}
    - {quantity: "Table I, CVFH N=10, total", value: 100.0, unit: "%", metric: "recognition_pct/cvfh_n10", note: "31/31"}
    - {quantity: "Table I, VFH N=5, total", value: 67.7, unit: "%", metric: "recognition_pct/vfh_n5", note: "21/31"}
    - {quantity: "Table I, VFH N=10, total", value: 77.4, unit: "%", metric: "recognition_pct/vfh_n10", note: "24/31"}
    - {quantity: "Sec. V, hidden 0-order affordances right for every positive recognition", value: 100.0, unit: "%", metric: "affordance_pct/cvfh_n10"}
  claims:
    - id: cvfh_beats_vfh_n5
      statement: "Sec. V, Table I: CVFH outperforms VFH, recognising more objects (26 vs 21 of 31 at N = 5)"
      higher: {name: "CVFH, N = 5", successes: correct_count/cvfh_n5, n: objects/cvfh_n5}
      than: {name: "VFH, N = 5", successes: correct_count/vfh_n5, n: objects/vfh_n5}
    - id: cvfh_beats_vfh_n10
      statement: "Sec. V, Table I: CVFH outperforms VFH, recognising more objects (31 vs 24 of 31 at N = 10)"
      higher: {name: "CVFH, N = 10", successes: correct_count/cvfh_n10, n: objects/cvfh_n10}
      than: {name: "VFH, N = 10", successes: correct_count/vfh_n10, n: objects/vfh_n10}
  # Table I per scene, laid out next to ours (report table "table1"): key = our method label,
  # values = objects recognised with a correct pose in scenes 1-8.
  tables:
    - id: table1
      title: "Table I: recognition and pose estimation rates (objects with a correct pose / objects)"
      columns:
        - {key: cvfh_n5, header: "CVFH N=5", values: [2, 1, 3, 4, 3, 4, 4, 5]}
        - {key: cvfh_n10, header: "CVFH N=10", values: [2, 2, 3, 4, 4, 5, 5, 6]}
        - {key: vfh_n5, header: "VFH N=5", values: [2, 1, 3, 3, 2, 3, 3, 4]}
        - {key: vfh_n10, header: "VFH N=10", values: [2, 1, 3, 3, 3, 4, 3, 5]}
stand_in_note: >-
  The paper captured 8 real Kinect scenes of 6 real objects and judged poses visually. Here the
  objects are the procedural CAD stand-ins (cylinder, ball, book, open box, mug, bowl; variant 0,
  household sizes) and the same meshes are the model database, as in a CAD-trained setting; scenes
  are composed by datasets/scenes/tabletop (objects dropped on stable hull faces, one occluder in
  front of the target, footprint circles >= 3 cm apart so that Euclidean clustering at 2 cm can
  separate them: objects that touch in 3D would merge into one cluster), rendered with OSMesa at
  640x480 and passed through the Kinect v1 noise model (Nguyen 2012 axial/lateral noise,
  dropouts, 1/8 px disparity quantisation). "Correct" is objective instead of visual: right model
  and MSSD <= 0.1 x diameter under the model's symmetries (BOP19 MSSD). Training: 42 views on an
  icosahedron (level 1) at 1 m, noise-free. Segmentation thresholds are not given in the paper
  (plane 1 cm, clusters 2 cm, PCL tutorial values). 31 recognitions is a small sample:
  table1_randomized.yaml gives 95% Wilson intervals over 200 scenes. ESF (PCL) runs through the same
  pipeline as a head-to-head row (no paper number); OUR-CVFH (PCL, cluster refinement off since it aborts on noisy views, see methods) is another head-to-head row.
  Every object of a scene lies wholly inside the image (all sampled model points) with >=
  min_cluster_points visible pixels, else the scene is redrawn (up to 40 draws, models reshuffled
  every 8; the table top is 0.7 x 0.5 m, small enough for every object on it to fit in the image).
  Counting: the denominator is the objects in view (every object of an accepted draw); an object with
  fewer than min_cluster_points points above the table plane is reported as not segmentable (its own
  column) and stays in the denominator as a failure; objects out of view (only if no draw had all in
  view) are counted apart, outside the denominator.
seed: 1
dataset:
  kind: procedural
  categories: [cylinder, ball, book, open_box, mug, bowl]
  variant: 0
affordance_labels: affordances.json
scenes:
  objects_per_scene: [2, 2, 3, 4, 4, 5, 5, 6]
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
  # p01_our_cvfh: PCL OUR-CVFH through the same pipeline (head-to-head row, no paper number).
  - {name: p01_our_cvfh, label: our_cvfh_n10, params: {num_candidates: 10}}
  - {name: p01_esf, label: esf_n10, params: {num_candidates: 10}}
quick:
  scenes:
    objects_per_scene: [3]
  train_views: {level: 0}
  camera: {width: 320, height: 240}
  segmentation: {min_cluster_points: 40}
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): the paper's
# own table (8 scenes, 31 objects: below the floor of 39, so no scene is cut; 95 % Wilson half-width
# <= 16.6 points) with the paper's methods only: OUR-CVFH and ESF, head-to-head rows without a paper
# number, are left out (they run at size full and in head_to_head/p01_recognition.yaml). With all six
# methods it measured 96 CPU-s at --threads 2 (one ESF recognition costs ~2.5x a CVFH one).
default:
  methods:
    - {name: p01_cvfh, label: cvfh_n5, params: {num_candidates: 5}}
    - {name: p01_cvfh, label: cvfh_n10, params: {num_candidates: 10}}
    - {name: p01_vfh, label: vfh_n5, params: {num_candidates: 5}}
    - {name: p01_vfh, label: vfh_n10, params: {num_candidates: 10}}
