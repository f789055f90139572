# Paper p15, Table II: model accuracy on the training data and leave-one-out, 63-object database
# scanned on a turntable every 15 degrees (1512 partial Kinect views).
id: p15_table2
title: "p15 Table II: training and leave-one-out accuracy on the 63-object turntable database"
task: p15_turntable
paper:
  citation: "Kanezaki, Marton, Pangercic, Harada, Kuniyoshi, Beetz, Rusu: Voxelized Shape and Color Histograms for RGB-D, IROS 2011 Workshop on Active Semantic Perception"
  source: "Table II"
  table:
    columns: [GRSD2, C3-HLAC, ConVOSCH, VOSCH]
    LSM: ["43.65 (39.48)", "99.67 (99.6)", "99.8 (99.74)", "99.8 (99.67)"]
    SVM: ["99.07 (73.81)", "99.87 (99.6)", "99.87 (99.67)", "99.8 (98.94)"]
  published:
    - {quantity: "Table II, VFH + NN (head-to-head), training", value: null, unit: "%", metric: "train_accuracy_pct/pcl_vfh_nn", note: "not in the paper: baseline on the same views"}
    - {quantity: "Table II, VFH + NN (head-to-head), leave-one-out", value: null, unit: "%", metric: "loo_accuracy_pct/pcl_vfh_nn", note: "not in the paper: baseline on the same views"}
stand_in_note: >-
  The paper's 63 real objects and its Kinect scans are not published. Ours: 14 procedural household
  categories x 3 seeded variants (42), the 10 YCB meshes of /work/shared/data/ycb (flat material
  colours where their textures are absent), and 11 look-alikes that repeat an object's geometry with
  its RGB channels permuted (same pattern, other hues), standing in for the paper's
  "different brands of milk boxes". Each object is rendered alone (no turntable or table to segment)
  at 24 yaw steps of 15 degrees from 0.8 m at 40 degrees elevation (the paper gives neither) with the
  Kinect v1 noise model (Nguyen 2012). Leave-one-out holds out one turntable angle at a time (24
  models: for the held-out view's own object the training set is exactly the paper's other 23 views;
  the other objects also lack that angle) instead of the paper's 1512 one-view retrainings, and is
  evaluated at every 3rd angle (8 of 24 folds) to fit the nightly budget; training accuracy uses all
  1512 views. Until the p15 method names are registered the file runs the VFH baseline only.
seed: 1
database:
  procedural:
    categories: [cylinder, can, ball, box, book, open_box, mug, cup, bowl, plate, bottle, cone, torus, die]
    variants: 3
  ycb: [YcbCrackerBox, YcbFoamBrick, YcbGelatinBox, YcbMasterChefCan, YcbMustardBottle, YcbPottedMeatCan,
        YcbPowerDrill, YcbTomatoSoupCan, YcbBanana, YcbScissors]
  lookalikes:
    - {base: box_00, permutation: gbr}
    - {base: box_01, permutation: brg}
    - {base: book_00, permutation: gbr}
    - {base: can_00, permutation: gbr}
    - {base: can_01, permutation: brg}
    - {base: bottle_00, permutation: gbr}
    - {base: mug_00, permutation: gbr}
    - {base: cup_01, permutation: brg}
    - {base: ycb_cracker_box, permutation: gbr}
    - {base: ycb_gelatin_box, permutation: brg}
    - {base: ycb_tomato_soup_can, permutation: gbr}
turntable: {step_deg: 15, elevation_deg: 40, radius_m: 0.8, width: 640, height: 480, noise: kinect}
protocol:
  leave_out: angle
  loo_angle_stride: 3
methods:
  - {name: pcl_vfh_nn, descriptor: VFH, classifier: NN}
quick:
  database:
    procedural:
      categories: [can, box, mug]
      variants: 1
    ycb: [YcbMustardBottle]
    lookalikes:
      - {base: box_00, permutation: gbr}
  turntable: {step_deg: 90, width: 320, height: 240}
  protocol:
    loo_angle_stride: 1
