# Paper p03, Sec. V-C: 3D models as training data (Tables VII-XIII). The same four test folds of field
# segments are classified against 43 templates scanned from separate "CAD" models at 8 yaw angles.
id: p03_cad_trained
title: "p03 Tables VII-XIII: 7-class LIDAR segments, CAD-template-trained (global PCA, spin images, FPFH, template ICP grid)"
task: p03_lidar_classification
paper:
  citation: "Can a 3D Classifier Be Trained Without Field Samples? (ICRA 2011 workshop era; authors not printed in our copy)"
  source: "Tables VII-XIII"
  published:
    - {quantity: "Table VIII, global PCA + 1-NN, CAD-trained, accuracy", value: 0.61, unit: fraction, metric: accuracy/global_pca,
      why: {kind: stand_in, text: "our CAD-vs-field gap stands in for the paper's web-model gap, size unknown: p03_domain_gap_sweep measures global PCA at 0.58 with gap 0 falling to 0.47 at gap 1 (full size, README)"}}
    - {quantity: "Table VIII, global PCA, std across folds", value: 0.03, unit: fraction, metric: accuracy_std/global_pca}
    - {quantity: "Table IX, spin images, CAD-trained, accuracy (printed)", value: 0.46, unit: fraction, metric: accuracy/spin_images,
       note: "the printed matrix's pooled diagonal gives 181/355 = 0.51"}
    - {quantity: "Table X, FPFH, CAD-trained, accuracy (printed)", value: 0.41, unit: fraction, metric: accuracy/fpfh,
       note: "the printed matrix's pooled diagonal gives 163/355 = 0.46",
      why: {kind: open, text: "not established. Known: our gap takes FPFH only from 0.66 (gap 0) to 0.58 (gap 1) in p03_domain_gap_sweep (full size), not to the paper's collapse; the paper's printed 0.41 disagrees with its own Table X matrix (0.46; notes, risk 8)"}}
    - {quantity: "Table XI, ICP 3D, ICP residual (Eq. 1)", value: 0.42, unit: fraction, metric: accuracy/icp_3d_eq1,
      why: {kind: open, text: "not established. Known: the paper's Eq. 1 is garbled (squared norm or not; notes, risk 1) and its Eq. 1 rows are below its Eq. 2 rows by 0.15-0.29, ours within 0.06 of them (README); ICP is capped at 64 points and 10 iterations (stand_in_note)"}}
    - {quantity: "Table XI, ICP 2.5D, ICP residual (Eq. 1)", value: 0.45, unit: fraction, metric: accuracy/icp_2_5d_eq1,
      why: {kind: open, text: "not established. Known: the paper's Eq. 1 is garbled (squared norm or not; notes, risk 1) and its Eq. 1 rows are below its Eq. 2 rows by 0.15-0.29, ours within 0.06 of them (README); ICP is capped at 64 points and 10 iterations (stand_in_note)"}}
    - {quantity: "Table XI, ICP 2D, ICP residual (Eq. 1)", value: 0.44, unit: fraction, metric: accuracy/icp_2d_eq1,
      why: {kind: open, text: "not established. Known: the paper's Eq. 1 is garbled (squared norm or not; notes, risk 1) and its Eq. 1 rows are below its Eq. 2 rows by 0.15-0.29, ours within 0.06 of them (README); ICP is capped at 64 points and 10 iterations (stand_in_note)"}}
    - {quantity: "Table XI, ICP 3D, symmetric residual (Eq. 2)", value: 0.61, unit: fraction, metric: accuracy/icp_3d_eq2}
    - {quantity: "Table XI, ICP 2.5D, symmetric residual (Eq. 2)", value: 0.71, unit: fraction, metric: accuracy/icp_2_5d_eq2}
    - {quantity: "Table XI, ICP 2D, symmetric residual (Eq. 2)", value: 0.73, unit: fraction, metric: accuracy/icp_2d_eq2}
    - {quantity: "Table XI, no ICP, symmetric residual (Eq. 2)", value: 0.61, unit: fraction, metric: accuracy/no_icp_eq2}
    - {quantity: "Table XIII, ICP 2D symmetric, pooled accuracy", value: 0.730, unit: fraction, metric: pooled_accuracy/icp_2d_eq2}
    - {quantity: "Table XIII text, ICP 2D symmetric, trunk+pole+sign merged", value: 0.90, unit: fraction,
       metric: merged_accuracy/icp_2d_eq2}
stand_in_note: >-
  Template ICP runs on 0.2 m voxels with at most 64 points per cloud and at most 10 ICP iterations
  (the paper aligned full segments and gives no iteration count or voxel size), to fit the nightly
  budget on 2 shared cores: with ~280 field templates per fold the six ICP rows cost ~90% of the
  field-trained run (ICP 3D the most; each Eq. 1 / Eq. 2 pair repeats the same alignment). The same
  caps in all three p03 files, so field- and CAD-trained numbers compare at equal ICP budget.
  Test data as p03_field_trained (374 procedural urban objects along a street, HDL-64E scans at 3-40 m,
  stratified seeded folds). Instead of web CAD models rendered in Blender, the templates are separate
  procedural instances (another generator seed, the nominal variant first, a per-class systematic size
  bias of up to +/-20%: another "style") scanned alone, without ground or occlusion, by a clean
  (noise-free) range sensor on a uniform 0.1 x 0.1 deg grid from 10 m at 8 yaw angles, then voxel
  down-sampled at 5 cm. The per-class template counts are Table VII's; the paper's manual view choice is
  replaced by a fixed rule (8 views for classes with a front, one view per model otherwise, models at
  different yaws). The real outdoor clouds car6.pcd and lamppost.pcd (PCL test data) are classified as a
  sanity check, skipped when the data is absent.
seed: 1
field:
  class_counts: {car: 134, pedestrian: 47, tree: 51, building: 13, trunk: 32, pole: 50, traffic_sign: 47}
cad:
  templates:
    car: {models: 1, views: 8}
    pedestrian: {models: 2, views: 8}
    tree: {models: 2, views: 1}
    building: {models: 1, views: 8}
    trunk: {models: 3, views: 1}
    pole: {models: 2, views: 1}
    traffic_sign: {models: 4, views: 1}
  distance_m: 10.0
  dense_step_deg: 0.1
  voxel_m: 0.05
  style_bias: 0.2
  gap: {shape: 1.0, density: 1.0, noise: 1.0}
evaluation: {training: cad, folds: 4}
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
real_clouds:
  - {name: car6, label: car}
  - {name: lamppost, label: pole}
tables:
  - kind: template_counts
    id: table_vii_template_counts
    title: "Table VII: templates generated from 3D models per class (paper total 43)"
    paper: {car: 8, pedestrian: 16, tree: 2, building: 8, trunk: 3, pole: 2, traffic_sign: 4}
  - kind: confusion
    id: table_viii_global_pca
    title: "Table VIII: confusion matrix, global PCA + 1-NN, CAD templates (paper 0.61; its tree row sums to 56)"
    method: global_pca
    paper:
      - [124, 2, 0, 8, 0, 0, 0]
      - [0, 43, 0, 4, 0, 0, 0]
      - [8, 0, 19, 22, 7, 0, 0]
      - [5, 0, 0, 8, 0, 0, 0]
      - [2, 1, 0, 1, 15, 10, 3]
      - [0, 1, 0, 0, 27, 16, 6]
      - [0, 3, 0, 0, 19, 22, 3]
  - kind: confusion
    id: table_ix_spin_images
    title: "Table IX: confusion matrix, spin images, CAD templates (paper printed 0.46, matrix 0.51 over 355 objects)"
    method: spin_images
    paper:
      - [92, 30, 0, 4, 0, 0, 0]
      - [0, 42, 0, 1, 0, 0, 1]
      - [4, 0, 32, 14, 0, 0, 0]
      - [3, 0, 1, 11, 0, 0, 0]
      - [1, 18, 0, 10, 0, 2, 0]
      - [1, 23, 0, 14, 0, 4, 0]
      - [0, 43, 0, 4, 0, 0, 0]
  - kind: confusion
    id: table_x_fpfh
    title: "Table X: confusion matrix, FPFH, CAD templates (paper printed 0.41, matrix 0.46 over 355 objects)"
    method: fpfh
    paper:
      - [82, 33, 4, 4, 3, 0, 0]
      - [0, 42, 1, 1, 0, 0, 0]
      - [0, 19, 27, 1, 3, 0, 0]
      - [4, 0, 0, 11, 0, 0, 0]
      - [0, 10, 5, 15, 1, 0, 0]
      - [1, 9, 1, 27, 4, 0, 0]
      - [0, 29, 1, 14, 3, 0, 0]
  - kind: accuracy_grid
    id: table_xi_accuracy_grid
    title: "Table XI: four-fold CV accuracy, mean (std), 3D models as templates"
    row_labels: [ICP residual (Eq. 1), symmetric residual (Eq. 2)]
    column_labels: [ICP 3D, ICP 2.5D, ICP 2D, no ICP]
    methods:
      - [icp_3d_eq1, icp_2_5d_eq1, icp_2d_eq1, x]
      - [icp_3d_eq2, icp_2_5d_eq2, icp_2d_eq2, no_icp_eq2]
    paper: [[0.42, 0.45, 0.44, x], [0.61, 0.71, 0.73, 0.61]]
    paper_std: [[0.07, 0.07, 0.13, x], [0.09, 0.06, 0.07, 0.08]]
  - kind: times
    id: table_xii_times
    title: "Table XII: time per test segment by class (ours: ms, C++; paper: minutes, Python, 43 templates)"
    methods: [icp_3d_eq2, icp_2_5d_eq2, icp_2d_eq2]
    paper_minutes:
      - [1.2, 1.0, 2.7, 6.6, 0.7, 0.7, 0.7]
      - [0.8, 0.7, 2.0, 4.6, 0.5, 0.5, 0.4]
      - [0.7, 0.6, 1.8, 4.6, 0.4, 0.5, 0.4]
  - kind: confusion
    id: table_xiii_icp_2d_symmetric
    title: "Table XIII: confusion matrix, ICP 2D + symmetric residual, 3D models as templates (paper 0.73)"
    method: icp_2d_eq2
    paper:
      - [125, 8, 1, 0, 0, 0, 0]
      - [0, 46, 1, 0, 0, 0, 0]
      - [4, 0, 38, 2, 7, 0, 0]
      - [2, 0, 4, 7, 0, 0, 0]
      - [0, 4, 0, 0, 12, 7, 9]
      - [0, 3, 0, 0, 14, 14, 19]
      - [0, 2, 0, 0, 6, 8, 31]
quick:
  field:
    class_counts: {car: 8, pedestrian: 4, tree: 4, building: 4, trunk: 4, pole: 4, traffic_sign: 4}
  cad:
    templates:
      car: {models: 1, views: 4}
      pedestrian: {models: 1, views: 4}
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): as written (374
# segments, 4 folds); it runs in under 60 s (README, Measured).
default: {}
