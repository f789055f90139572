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
    - {quantity: "Table II, GRSD2 + LSM, training data", value: 43.65, unit: "%", metric: "train_accuracy_pct/grsd2_lsm",
      why: {kind: protocol, text: "size default trains on 4 views per object (90-degree steps) instead of 24; at full size training accuracy is 52.4 (README), within 10 points of the paper"}}
    - {quantity: "Table II, GRSD2 + LSM, leave-one-out", value: 39.48, unit: "%", metric: "loo_accuracy_pct/grsd2_lsm"}
    - {quantity: "Table II, C3-HLAC + LSM, training data", value: 99.67, unit: "%", metric: "train_accuracy_pct/c3hlac_lsm"}
    - {quantity: "Table II, C3-HLAC + LSM, leave-one-out", value: 99.6, unit: "%", metric: "loo_accuracy_pct/c3hlac_lsm",
      why: {kind: open, text: "not established: 83.3 at size default (training 98.4), 88.7 at full size before the Kinect colour model (README). Known: size default's 90-degree steps hold out a view 90 degrees from its neighbours; the c-sensitivity rows below are measured for VOSCH only"}}
    - {quantity: "Table II, ConVOSCH + LSM, training data", value: 99.8, unit: "%", metric: "train_accuracy_pct/convosch_lsm"}
    - {quantity: "Table II, ConVOSCH + LSM, leave-one-out", value: 99.74, unit: "%", metric: "loo_accuracy_pct/convosch_lsm",
      why: {kind: open, text: "not established: 88.1 at size default (training 100), 90.3 at full size before the Kinect colour model (README). Known: size default's 90-degree steps hold out a view 90 degrees from its neighbours; the c-sensitivity rows below are measured for VOSCH only"}}
    - {quantity: "Table II, VOSCH + LSM, training data", value: 99.8, unit: "%", metric: "train_accuracy_pct/vosch_lsm",
      why: {kind: stand_in, text: "within 1 point since the Kinect colour model and the float-precision eigenvalue cut (issue 19: noise-free colour and flat YCB materials left 38 of 63 classes below rank 50): 99.2 at size default, 82.9 without them"}}
    - {quantity: "Table II, VOSCH + LSM, leave-one-out", value: 99.67, unit: "%", metric: "loo_accuracy_pct/vosch_lsm",
      why: {kind: stand_in, text: "c = 50 is above what our classes support: the c-sensitivity rows of this file give leave-one-out 91.3 / 84.9 / 82.5 / 81.0 / 81.0 at c = 10 / 20 / 30 / 40 / 50 (training 98.0 - 99.6 at every c), measured at size default, whose 90-degree steps lower leave-one-out further (full size 79.7 before the colour model, README)"}}
    - {quantity: "Table II, GRSD2 + SVM, training data", value: 99.07, unit: "%", metric: "train_accuracy_pct/grsd2_svm"}
    - {quantity: "Table II, GRSD2 + SVM, leave-one-out", value: 73.81, unit: "%", metric: "loo_accuracy_pct/grsd2_svm",
      why: {kind: protocol, text: "size default trains on 4 views per object (90-degree steps) instead of 24; at full size leave-one-out is 75.3 (README), within 10 points of the paper"}}
    - {quantity: "Table II, C3-HLAC + SVM, training data", value: 99.87, unit: "%", metric: "train_accuracy_pct/c3hlac_svm"}
    - {quantity: "Table II, C3-HLAC + SVM, leave-one-out", value: 99.6, unit: "%", metric: "loo_accuracy_pct/c3hlac_svm"}
    - {quantity: "Table II, ConVOSCH + SVM, training data", value: 99.87, unit: "%", metric: "train_accuracy_pct/convosch_svm"}
    - {quantity: "Table II, ConVOSCH + SVM, leave-one-out", value: 99.67, unit: "%", metric: "loo_accuracy_pct/convosch_svm"}
    - {quantity: "Table II, VOSCH + SVM, training data", value: 99.8, unit: "%", metric: "train_accuracy_pct/vosch_svm"}
    - {quantity: "Table II, VOSCH + SVM, leave-one-out", value: 98.94, unit: "%", metric: "loo_accuracy_pct/vosch_svm"}
    - {quantity: "Table II, VFH + NN (head-to-head), training", value: null, unit: "%", metric: "train_accuracy_pct/vfh_nn", note: "not in the paper: baseline on the same views"}
    - {quantity: "Table II, VFH + NN (head-to-head), leave-one-out", value: null, unit: "%", metric: "loo_accuracy_pct/vfh_nn", note: "not in the paper: baseline on the same views"}
    - {quantity: "Table II, CVFH + NN (head-to-head), training", value: null, unit: "%", metric: "train_accuracy_pct/cvfh_nn", note: "not in the paper: baseline on the same views"}
    - {quantity: "Table II, CVFH + NN (head-to-head), leave-one-out", value: null, unit: "%", metric: "loo_accuracy_pct/cvfh_nn", note: "not in the paper: baseline on the same views"}
    - {quantity: "Table II, ESF + NN (head-to-head), training", value: null, unit: "%", metric: "train_accuracy_pct/esf_nn", note: "not in the paper: baseline on the same views"}
    - {quantity: "Table II, ESF + NN (head-to-head), leave-one-out", value: null, unit: "%", metric: "loo_accuracy_pct/esf_nn", note: "not in the paper: baseline on the same views"}
    - {quantity: "Table II, VOSCH + LSM c = 10 (c-sensitivity), training", value: null, unit: "%", metric: "train_accuracy_pct/vosch_lsm_c10", note: "not in the paper: the paper uses c = 50"}
    - {quantity: "Table II, VOSCH + LSM c = 10 (c-sensitivity), leave-one-out", value: null, unit: "%", metric: "loo_accuracy_pct/vosch_lsm_c10", note: "not in the paper: the paper uses c = 50"}
    - {quantity: "Table II, VOSCH + LSM c = 20 (c-sensitivity), training", value: null, unit: "%", metric: "train_accuracy_pct/vosch_lsm_c20", note: "not in the paper: the paper uses c = 50"}
    - {quantity: "Table II, VOSCH + LSM c = 20 (c-sensitivity), leave-one-out", value: null, unit: "%", metric: "loo_accuracy_pct/vosch_lsm_c20", note: "not in the paper: the paper uses c = 50"}
    - {quantity: "Table II, VOSCH + LSM c = 30 (c-sensitivity), training", value: null, unit: "%", metric: "train_accuracy_pct/vosch_lsm_c30", note: "not in the paper: the paper uses c = 50"}
    - {quantity: "Table II, VOSCH + LSM c = 30 (c-sensitivity), leave-one-out", value: null, unit: "%", metric: "loo_accuracy_pct/vosch_lsm_c30", note: "not in the paper: the paper uses c = 50"}
    - {quantity: "Table II, VOSCH + LSM c = 40 (c-sensitivity), training", value: null, unit: "%", metric: "train_accuracy_pct/vosch_lsm_c40", note: "not in the paper: the paper uses c = 50"}
    - {quantity: "Table II, VOSCH + LSM c = 40 (c-sensitivity), leave-one-out", value: null, unit: "%", metric: "loo_accuracy_pct/vosch_lsm_c40", note: "not in the paper: the paper uses c = 50"}
stand_in_note: >-
  The paper's 63 real objects and its Kinect scans are not published. Ours: 14 procedural household
  categories x 3 seeded variants (42), the 10 YCB meshes of /work/shared/data/ycb (flat material
  colours where their textures are absent), and 11 look-alikes that repeat an object's geometry with
  its RGB channels permuted (same pattern, other hues), standing in for the paper's
  "different brands of milk boxes". Each object is rendered alone (no turntable or table to segment)
  at 24 yaw steps of 15 degrees from 0.8 m at 40 degrees elevation (the paper gives neither) with the
  Kinect v1 noise model (Nguyen 2012). Colour: the paper's views are real Kinect colour, so ours pass
  the Kinect v1 colour camera model (renderers/sensors/kinect_rgb_model.h: shot and read noise on a
  GRBG mosaic, bilinear demosaicing, unity white balance; rgb_noise: kinect): noise-free rendered
  colour on flat-coloured meshes leaves most classes fewer non-zero autocorrelation eigenvalues than
  c = 50 (issue 19: 38 of 63 at 45-degree steps), so c spanned each class's whole range. The LSM eigenvalue cut is the float
  descriptors' numerical rank (LsmParams::input_unit_roundoff), and the rows "LSM c=10" .. "LSM c=40"
  (VOSCH only, not in the paper) show how the VOSCH + LSM accuracy depends on the paper's c = 50.
  Leave-one-out holds out one turntable angle at a time (for
  the held-out view's own object the training set is exactly the paper's "remaining views"; the
  other objects also lack that angle) instead of the paper's one-view retrainings (1512 x 9
  retrainings do not fit; 24 fold models do). Sizes are the paper's: 63 objects x 24 views of 15
  degrees = 1512 views at 640 x 480, leave-one-out at every angle; each view's descriptors are
  computed once per run and shared by all methods and folds (descriptor_cache; the fold models
  retrain only the classifiers, and the Otsu thresholds, the min-max scaling and the PCA per fold).
  LSM: d = 100 (GRSD2 uncompressed), c = 50 (10 for GRSD2), paper Sec. VI-C2. Head-to-head (not in
  the paper): vfh_nn = PCL VFH + nearest training view (pcl_vfh_nn); cvfh_nn and esf_nn = p01's
  CVFH and seeded ESF (p01_cvfh_nn, p01_esf_nn: nearest training view under p01's Eq. 7 metric, CVFH
  taking the minimum over region pairs), their descriptors also computed once per view
  (descriptor_cache).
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
turntable: {step_deg: 15, elevation_deg: 40, radius_m: 0.8, width: 640, height: 480, noise: kinect, rgb_noise: kinect}
protocol:
  leave_out: angle
  loo_angle_stride: 1
methods:
  - {name: p15_grsd2_lsm, label: grsd2_lsm, descriptor: GRSD2, classifier: LSM, params: {pca_dims: 0, subspace_dims: 10}}
  - {name: p15_c3hlac_lsm, label: c3hlac_lsm, descriptor: C3-HLAC, classifier: LSM, params: {pca_dims: 100, subspace_dims: 50}}
  - {name: p15_convosch_lsm, label: convosch_lsm, descriptor: ConVOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 50}}
  - {name: p15_vosch_lsm, label: vosch_lsm, descriptor: VOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 50}}
  - {name: p15_vosch_lsm, label: vosch_lsm_c10, descriptor: VOSCH, classifier: "LSM c=10", params: {pca_dims: 100, subspace_dims: 10}}
  - {name: p15_vosch_lsm, label: vosch_lsm_c20, descriptor: VOSCH, classifier: "LSM c=20", params: {pca_dims: 100, subspace_dims: 20}}
  - {name: p15_vosch_lsm, label: vosch_lsm_c30, descriptor: VOSCH, classifier: "LSM c=30", params: {pca_dims: 100, subspace_dims: 30}}
  - {name: p15_vosch_lsm, label: vosch_lsm_c40, descriptor: VOSCH, classifier: "LSM c=40", params: {pca_dims: 100, subspace_dims: 40}}
  - {name: p15_grsd2_svm, label: grsd2_svm, descriptor: GRSD2, classifier: SVM}
  - {name: p15_c3hlac_svm, label: c3hlac_svm, descriptor: C3-HLAC, classifier: SVM}
  - {name: p15_convosch_svm, label: convosch_svm, descriptor: ConVOSCH, classifier: SVM}
  - {name: p15_vosch_svm, label: vosch_svm, descriptor: VOSCH, classifier: SVM}
  - {name: pcl_vfh_nn, label: vfh_nn, descriptor: VFH, classifier: NN}
  - {name: p01_cvfh_nn, label: cvfh_nn, descriptor: CVFH, classifier: NN}
  - {name: p01_esf_nn, label: esf_nn, descriptor: ESF, classifier: NN}
quick:
  database:
    procedural:
      categories: [can, box, mug]
      variants: 1
    ycb: [YcbMustardBottle]
    lookalikes:
      - {base: box_00, permutation: gbr}
  turntable: {step_deg: 90, width: 160, height: 120}
  protocol:
    loo_angle_stride: 2
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): the 63-object
# database at 90-degree turntable steps (4 views per object, 252 views, the training floor; training
# accuracy on all of them) and leave-one-out at every 4th angle (0 degrees: 1 fold model, 63 held-out
# views per method, 95 % Wilson half-width <= 12.0 points). Neighbouring training views are 90 degrees
# apart instead of 15, so leave-one-out accuracies are lower than at full size. It measured 64 CPU-s
# (116 s wall on the shared machine) at --threads 2; p15 is over its 110 CPU-s share at the floor.
default:
  turntable: {step_deg: 90}
  protocol: {loo_angle_stride: 4}
