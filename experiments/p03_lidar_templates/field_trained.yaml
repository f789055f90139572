# Paper p03, Sec. V-B: field segments as training data (Tables I-VI). Every segment of the three other
# folds is a training sample / template; the test fold's segments are classified; 4-fold CV.
id: p03_field_trained
title: "p03 Tables I-VI: 7-class LIDAR segments, field-trained (global PCA, spin images, FPFH, template ICP grid)"
task: p03_lidar_classification
paper:
  citation: "Can a 3D Classifier Be Trained Without Field Samples? (ICRA 2011 workshop era; authors not printed in our copy)"
  source: "Tables I-VI"
  published:
    - {quantity: "Table I, global PCA + 1-NN, accuracy (fold mean)", value: 0.68, unit: fraction, metric: accuracy/global_pca}
    - {quantity: "Table I, global PCA, std across folds", value: 0.04, unit: fraction, metric: accuracy_std/global_pca}
    - {quantity: "Table I text, global PCA, trunk+pole+sign merged", value: 0.86, unit: fraction, metric: merged_accuracy/global_pca}
    - {quantity: "Table II, spin images + KNN(3), accuracy", value: 0.66, unit: fraction, metric: accuracy/spin_images,
       note: "the paper's matrix covers 354 objects (15 buildings), not 374"}
    - {quantity: "Table III, FPFH + KNN(3), accuracy", value: 0.66, unit: fraction, metric: accuracy/fpfh,
       note: "the paper's matrix covers 355 objects (15 buildings)",
      why: {kind: open, text: "not established. Known: our field segments are procedural objects (seeded variants, +/-15 % size variety) cut perfectly from ray-hit ids with the ground height known (stand_in_note), the paper's manually corrected real street segments; field-trained ICP, FPFH and spin images are above the paper at full size too, global PCA is not (README)"}}
    - {quantity: "Table IV, ICP 3D, ICP residual (Eq. 1)", value: 0.51, unit: fraction, metric: accuracy/icp_3d_eq1,
      why: {kind: open, text: "not established. Known: the paper's Eq. 1 is garbled (squared norm or not; notes, risk 1) and its Eq. 1 rows are below its Eq. 2 rows by 0.15-0.29, ours within 0.06 of them (README); ICP is capped at 64 points and 10 iterations (stand_in_note)"}}
    - {quantity: "Table IV, ICP 2.5D, ICP residual (Eq. 1)", value: 0.56, unit: fraction, metric: accuracy/icp_2_5d_eq1,
      why: {kind: open, text: "not established. Known: the paper's Eq. 1 is garbled (squared norm or not; notes, risk 1) and its Eq. 1 rows are below its Eq. 2 rows by 0.15-0.29, ours within 0.06 of them (README); ICP is capped at 64 points and 10 iterations (stand_in_note)"}}
    - {quantity: "Table IV, ICP 2D, ICP residual (Eq. 1)", value: 0.57, unit: fraction, metric: accuracy/icp_2d_eq1,
      why: {kind: open, text: "not established. Known: the paper's Eq. 1 is garbled (squared norm or not; notes, risk 1) and its Eq. 1 rows are below its Eq. 2 rows by 0.15-0.29, ours within 0.06 of them (README); ICP is capped at 64 points and 10 iterations (stand_in_note)"}}
    - {quantity: "Table IV, ICP 3D, symmetric residual (Eq. 2)", value: 0.66, unit: fraction, metric: accuracy/icp_3d_eq2,
      why: {kind: open, text: "not established. Known: our field segments are procedural objects (seeded variants, +/-15 % size variety) cut perfectly from ray-hit ids with the ground height known (stand_in_note), the paper's manually corrected real street segments; field-trained ICP, FPFH and spin images are above the paper at full size too, global PCA is not (README)"}}
    - {quantity: "Table IV, ICP 2.5D, symmetric residual (Eq. 2)", value: 0.72, unit: fraction, metric: accuracy/icp_2_5d_eq2,
      why: {kind: open, text: "not established. Known: our field segments are procedural objects (seeded variants, +/-15 % size variety) cut perfectly from ray-hit ids with the ground height known (stand_in_note), the paper's manually corrected real street segments; field-trained ICP, FPFH and spin images are above the paper at full size too, global PCA is not (README)"}}
    - {quantity: "Table IV, ICP 2D, symmetric residual (Eq. 2)", value: 0.73, unit: fraction, metric: accuracy/icp_2d_eq2,
      why: {kind: open, text: "not established. Known: our field segments are procedural objects (seeded variants, +/-15 % size variety) cut perfectly from ray-hit ids with the ground height known (stand_in_note), the paper's manually corrected real street segments; field-trained ICP, FPFH and spin images are above the paper at full size too, global PCA is not (README)"}}
    - {quantity: "Table IV, no ICP, symmetric residual (Eq. 2)", value: 0.65, unit: fraction, metric: accuracy/no_icp_eq2,
      why: {kind: open, text: "not established. Known: our field segments are procedural objects (seeded variants, +/-15 % size variety) cut perfectly from ray-hit ids with the ground height known (stand_in_note), the paper's manually corrected real street segments; field-trained ICP, FPFH and spin images are above the paper at full size too, global PCA is not (README)"}}
    - {quantity: "Table VI, ICP 2D symmetric, pooled accuracy (corrected pedestrian row)", value: 0.727, unit: fraction,
       metric: pooled_accuracy/icp_2d_eq2,
       note: "printed pedestrian row sums to 37; the note's reconstruction 1 36 0 0 0 8 2 gives 272/374",
      why: {kind: open, text: "not established. Known: our field segments are procedural objects (seeded variants, +/-15 % size variety) cut perfectly from ray-hit ids with the ground height known (stand_in_note), the paper's manually corrected real street segments; field-trained ICP, FPFH and spin images are above the paper at full size too, global PCA is not (README)"}}
stand_in_note: >-
  Template ICP runs on 0.2 m voxels with at most 64 points per cloud and at most 10 ICP iterations
  (the paper aligned full segments and gives no iteration count or voxel size), to fit the nightly
  budget on 2 shared cores: with ~280 field templates per fold the six ICP rows cost ~90% of the
  field-trained run (ICP 3D the most; each Eq. 1 / Eq. 2 pair repeats the same alignment). The same
  caps in all three p03 files, so field- and CAD-trained numbers compare at equal ICP budget.
  No field data: 374 procedural urban objects (CAD-library cars, pedestrians, trees, trunks, poles and
  traffic signs with seeded variants plus +/-15% anisotropic size variety; building = facade sections
  4-12 m wide) stand along a straight street and are scanned from a vehicle driving along it by the
  HDL-64E model (64 beams, 0.1728 deg azimuth, 2 cm range noise) at 3-40 m, with occlusion by
  neighbours; segments come from ray-hit ids (perfect segmentation, ground removed, ground height 0
  known). Class counts are the paper's; folds are stratified and seeded (the paper split its sequence
  into four non-overlapping parts). Methods are our C++ re-implementations (paper: Python leastsq ICP,
  C++ spin images, ROS FPFH), so times are in ms per segment, not minutes. Voxel size, ICP iterations
  and the other settings the paper omits are named params with documented defaults.
seed: 1
field:
  class_counts: {car: 134, pedestrian: 47, tree: 51, building: 13, trunk: 32, pole: 50, traffic_sign: 47}
evaluation: {training: field, folds: 4}
methods:
  - {label: global_pca, name: p03_global_pca}
  - {label: spin_images, name: p03_spin_images, params: {support_m: 5.0, keypoint_spacing_m: 0.3, max_keypoints: 64}}
  - {label: fpfh, name: p03_fpfh, params: {radius_m: 5.0, subsample_spacing_m: 0.3, max_keypoints: 64}}
  - {label: icp_3d_eq1, name: p03_template_icp, params: {alignment: icp_3d, residual: eq1, voxel_leaf_m: 0.2, max_points: 64, max_iterations: 10}}
  - {label: icp_2_5d_eq1, name: p03_template_icp, params: {alignment: icp_2_5d, residual: eq1, voxel_leaf_m: 0.2, max_points: 64, max_iterations: 10}}
  - {label: icp_2d_eq1, name: p03_template_icp, params: {alignment: icp_2d, residual: eq1, voxel_leaf_m: 0.2, max_points: 64, max_iterations: 10}}
  - {label: icp_3d_eq2, name: p03_template_icp, params: {alignment: icp_3d, residual: eq2_symmetric, voxel_leaf_m: 0.2, max_points: 64, max_iterations: 10}}
  - {label: icp_2_5d_eq2, name: p03_template_icp, params: {alignment: icp_2_5d, residual: eq2_symmetric, voxel_leaf_m: 0.2, max_points: 64, max_iterations: 10}}
  - {label: icp_2d_eq2, name: p03_template_icp, params: {alignment: icp_2d, residual: eq2_symmetric, voxel_leaf_m: 0.2, max_points: 64, max_iterations: 10}}
  - {label: no_icp_eq2, name: p03_template_icp, params: {alignment: none, residual: eq2_symmetric, voxel_leaf_m: 0.2, max_points: 64, max_iterations: 10}}
tables:
  - kind: class_counts
    id: field_class_counts
    title: "Sec. V-A: labelled segments per class (ours per fold) vs the paper"
    paper: {car: 134, pedestrian: 47, tree: 51, building: 13, trunk: 32, pole: 50, traffic_sign: 47}
  - kind: confusion
    id: table_i_global_pca
    title: "Table I: confusion matrix, global PCA + 1-NN, field-trained (paper accuracy 0.68)"
    method: global_pca
    paper:
      - [126, 4, 1, 2, 1, 0, 0]
      - [3, 38, 0, 1, 0, 0, 5]
      - [11, 0, 34, 4, 0, 2, 0]
      - [4, 2, 7, 0, 0, 0, 0]
      - [1, 0, 1, 0, 10, 7, 13]
      - [0, 0, 0, 0, 12, 28, 10]
      - [0, 3, 0, 0, 9, 15, 20]
  - kind: confusion
    id: table_ii_spin_images
    title: "Table II: confusion matrix, spin images + KNN (K=3), field-trained (paper 0.66; its matrix has 354 objects)"
    method: spin_images
    paper:
      - [126, 0, 0, 0, 0, 0, 0]
      - [31, 10, 0, 0, 0, 1, 1]
      - [8, 0, 42, 0, 0, 0, 0]
      - [2, 0, 3, 10, 0, 0, 0]
      - [6, 0, 1, 0, 13, 10, 1]
      - [15, 1, 0, 0, 3, 22, 1]
      - [29, 2, 0, 1, 0, 5, 10]
  - kind: confusion
    id: table_iii_fpfh
    title: "Table III: confusion matrix, FPFH + KNN (k=3), field-trained (paper 0.66; its matrix has 355 objects)"
    method: fpfh
    paper:
      - [104, 1, 14, 4, 1, 0, 2]
      - [2, 22, 4, 0, 0, 5, 11]
      - [3, 0, 46, 0, 0, 0, 1]
      - [5, 0, 2, 8, 0, 0, 0]
      - [0, 0, 1, 2, 15, 4, 9]
      - [1, 2, 1, 2, 6, 17, 13]
      - [3, 1, 2, 1, 12, 7, 21]
  - kind: accuracy_grid
    id: table_iv_accuracy_grid
    title: "Table IV: four-fold CV accuracy, mean (std), field templates"
    row_labels: [ICP residual (Eq. 1), symmetric residual (Eq. 2)]
    column_labels: [ICP 3D, ICP 2.5D, ICP 2D, no ICP]
    methods:
      - [icp_3d_eq1, icp_2_5d_eq1, icp_2d_eq1, x]
      - [icp_3d_eq2, icp_2_5d_eq2, icp_2d_eq2, no_icp_eq2]
    paper: [[0.51, 0.56, 0.57, x], [0.66, 0.72, 0.73, 0.65]]
    paper_std: [[0.18, 0.13, 0.11, x], [0.07, 0.08, 0.07, 0.08]]
  - kind: times
    id: table_v_times
    title: "Table V: time per test segment by class (ours: ms, C++; paper: minutes, Python, ~251 templates)"
    methods: [icp_3d_eq2, icp_2_5d_eq2, icp_2d_eq2]
    paper_minutes:
      - [4.0, 2.5, 8.4, 22.2, 1.7, 2.0, 1.7]
      - [4.0, 3.1, 8.5, 20.2, 2.0, 1.8, 1.5]
      - [3.6, 3.0, 8.5, 17.6, 1.9, 1.7, 1.7]
  - kind: confusion
    id: table_vi_icp_2d_symmetric
    title: "Table VI: confusion matrix, ICP 2D + symmetric residual, field-trained (paper 0.73; pedestrian row corrected)"
    method: icp_2d_eq2
    paper:
      - [129, 2, 2, 1, 0, 0, 0]
      - [1, 36, 0, 0, 0, 8, 2]
      - [8, 0, 39, 2, 2, 0, 0]
      - [9, 0, 2, 2, 0, 0, 0]
      - [0, 1, 0, 0, 7, 17, 7]
      - [0, 1, 0, 0, 2, 43, 4]
      - [0, 1, 0, 0, 11, 19, 16]
quick:
  field:
    class_counts: {car: 8, pedestrian: 4, tree: 4, building: 4, trunk: 4, pole: 4, traffic_sign: 4}
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): half of each
# class's segments (189 of 374, every class kept, 4 folds): 189 classified segments per method, 95 %
# Wilson half-width <= 7.1 points; the next halving (95) would be the last above the floor of 93.
default:
  field:
    class_counts: {car: 67, pedestrian: 24, tree: 26, building: 7, trunk: 16, pole: 25, traffic_sign: 24}
