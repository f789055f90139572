# Paper p07 (ODUfinder), beyond the paper (issue 22, beyond.yaml's third study; Mode A, the kitchen of Table II):
# how the ROIs and the recognition degrade with the calibration error between the depth camera that finds the
# clusters and the colour camera whose image is queried. The paper's PR2 segments the Kinect cloud and projects
# each cluster into another camera's image (Sec. IV-A); it gives neither that calibration nor its error. Here
# the views are one camera, so the clusters are projected through a camera pose off by a rotation of
# roi_extrinsic_error.rotation_deg about a seeded axis (per view) and, fixed, 1 cm along a seeded direction;
# the sweep takes the rotation from 0 (the 1 cm translation alone) to 4 degrees; every value shares each view's
# drawn axis and direction. Per value: the IoU of each ROI
# box (unpadded) with its object's visible mask box, the share of ROIs at IoU >= 0.5, and the methods' ROI
# accuracy and top-1 (p07_table2's quantities).
id: p07_beyond_extrinsics
title: "p07 beyond the paper: Mode A ROIs vs the depth-to-colour camera calibration error (IoU, recognition)"
task: p07_retrieval
suite: nightly
paper:
  citation: "D. Pangercic, V. Haltakov, M. Beetz: Fast and Robust Object Detection in Household Environments Using Vocabulary Trees with SIFT Descriptors (IROS 2011 workshop; title and authors not in the collection's text)"
  source: "Sec. IV-A (Mode A: clusters of the 3D cloud projected into the camera image); no table or figure of this"
stand_in_note: >-
  As p07_table2: procedurally textured products on a table seen from robot-head cameras (1.2-1.6 m high,
  30-60 degrees down) with the Kinect v1 noise model, p01's table-top segmentation, the database of 4 yaw
  views per product framed like catalogue photos. The colour camera is the depth camera displaced by the
  swept error (one camera renders both), so the error is the only difference between the two.
seed: 7
dataset: {kind: product_textures, categories: [box, can, bottle], instances_per_category: 17}
unknown_objects: {categories: [box], instances_per_category: 1, seed: 1001}
database_views: {kind: yaw_ring, count: 4, elevation_deg: 10, radius_m: 0.6}
database_frame_fill: 0.9
camera: {width: 640, height: 480}
scenes:
  - {name: scene_1, objects: [box_00, can_00, bottle_00, unknown_box_00], cameras: 52}
  - {name: scene_2, objects: [box_01, can_01, bottle_01], cameras: 11}
  - {name: scene_3, objects: [box_02, can_02, bottle_02], cameras: 24}
  - {name: scene_4, objects: [box_03, can_03, bottle_03], cameras: 12}
# 1 cm of translation: the order of a hand-eye calibration's residual (a value of ours; the paper gives none).
roi_extrinsic_error: {rotation_deg: 0, translation_m: 0.01}
protocol:
  sweep:
    key: roi_extrinsic_error.rotation_deg
    name: rotation_error_deg
    label: "depth-to-colour camera rotation error (degrees; translation error 1 cm)"
    values: [0, 0.5, 1, 2, 4]
methods:
  - name: p07_odufinder
    label: odufinder
  - name: p07_odufinder
    label: odufinder_whole_roi
    params: {cluster_queries: false, include_full_doc: true}
tolerances: {}
timing_noise_ratio: 1.5
quick:
  dataset: {categories: [box, can], instances_per_category: 2}
  camera: {width: 320, height: 240}
  scenes:
    - {name: scene_1, objects: [box_00, can_00, unknown_box_00], cameras: 1}
    - {name: scene_2, objects: [box_01, can_01], cameras: 1}
  protocol:
    sweep: {values: [0, 2]}
# default (nightly, <= 60 s a file): p07_table2's default database (12 products) and half its views (8: 3 / 2 /
# 2 / 1, ~20 ROIs a value; the IoU's standard error over them ~0.05) at 0 / 1 / 2 / 4 degrees (all five values
# took 70 s wall on the idle machine: each value builds its database); the full size runs 0.5 too.
default:
  protocol:
    sweep: {values: [0, 1, 2, 4]}
  dataset: {instances_per_category: 4}
  scenes:
    - {name: scene_1, objects: [box_00, can_00, bottle_00, unknown_box_00], cameras: 3}
    - {name: scene_2, objects: [box_01, can_01, bottle_01], cameras: 2}
    - {name: scene_3, objects: [box_02, can_02, bottle_02], cameras: 2}
    - {name: scene_4, objects: [box_03, can_03, bottle_03], cameras: 1}
