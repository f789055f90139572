# Head-to-head example, p03 LIDAR classification family: global PCA, spin images, FPFH and template
# ICP (2D, symmetric residual) on identical field segments and folds, segment by segment: accuracy
# with McNemar's exact test per pair, Holm-adjusted over the six pairs, and the accuracy per class.
# README.md here.
id: h2h_p03_lidar
title: "Head-to-head: global PCA vs spin images vs FPFH vs template ICP 2D (field-trained LIDAR segments)"
suite: nightly  # a head-to-head example, not one of the papers' tables
task: p03_lidar_classification
paper:
  citation: "Can a 3D Classifier Be Trained Without Field Samples? (ICRA 2011 workshop era), methods only"
  source: "Head-to-head"
stand_in_note: >-
  The synthetic HDL-64E street segments of p03_field_trained, fewer per class (153 instead of 374) to
  keep the four methods within a few minutes; 4-fold cross-validation, field-trained. Template ICP
  runs with the caps of the p03 files (0.2 m voxels, <= 64 points, <= 10 iterations). Every method
  classifies the same segments with the same training folds.
seed: 1
field:
  class_counts: {car: 40, pedestrian: 20, tree: 20, building: 13, trunk: 20, pole: 20, traffic_sign: 20}
evaluation: {training: field, folds: 4}
methods:
  - {label: global_pca, name: p03_global_pca}
  - {label: spin_images, name: p03_spin_images, params: {support_m: 5.0, keypoint_spacing_m: 0.3, max_keypoints: 64}}
  - {label: fpfh, name: p03_fpfh, params: {radius_m: 5.0, subsample_spacing_m: 0.3, max_keypoints: 64}}
  - {label: icp_2d_eq2, name: p03_template_icp, params: {alignment: icp_2d, residual: eq2_symmetric, voxel_leaf_m: 0.2, max_points: 64, max_iterations: 10}}
head_to_head:
  correct: correct
  class: truth
quick:
  field:
    class_counts: {car: 8, pedestrian: 4, tree: 4, building: 4, trunk: 4, pole: 4, traffic_sign: 4}
# Size `default` (scripts/run.sh): as written (153 segments).
default: {}
