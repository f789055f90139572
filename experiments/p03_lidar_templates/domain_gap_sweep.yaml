# Paper p03's central claim (Sec. V-C, Conclusion): alignment-based classification keeps its accuracy
# when the templates are CAD renders, while feature-based classifiers drop. Not a paper table: a sweep
# over the size of the field-vs-CAD gap (issue 7). At gap 0 the templates are scanned like the field
# data (HDL-64E angular steps, 2 cm range noise, the field generator's style); at gap 1 they are the
# clean CAD domain of p03_cad_trained (dense 0.1 deg grid, no noise, +/-20% per-class style bias).
# Each method's field-trained accuracy is the flat reference line.
id: p03_domain_gap_sweep
title: "p03 claim: CAD-trained accuracy vs size of the field-vs-CAD gap (shape style, sampling density, noise)"
suite: nightly  # a study beyond the paper's own tables (README, "Three sizes")
task: p03_lidar_classification
paper:
  citation: "Can a 3D Classifier Be Trained Without Field Samples? (ICRA 2011 workshop era; authors not printed in our copy)"
  source: "Sec. V-C claim (Tables VI vs XIII, II/III vs IX/X, I vs VIII)"
  published:
    - {quantity: "ICP 2D symmetric, CAD-trained (gap 1 analogue), Table XIII", value: 0.73, unit: fraction,
       metric: "accuracy/icp_2d_eq2/cad_gap1.00"}
    - {quantity: "ICP 2D symmetric, field-trained, Table VI", value: 0.73, unit: fraction, metric: "accuracy/icp_2d_eq2/field",
      why: {kind: open, text: "not established. Known: our field segments are procedural objects (seeded variants, +/-15 % size variety) cut perfectly from ray-hit ids with the ground height known (stand_in_note), the paper's manually corrected real street segments; field-trained ICP, FPFH and spin images are above the paper at full size too, global PCA is not (README)"}}
    - {quantity: "global PCA, CAD-trained, Table VIII", value: 0.61, unit: fraction, metric: "accuracy/global_pca/cad_gap1.00",
      why: {kind: stand_in, text: "our CAD-vs-field gap stands in for the paper's web-model gap, size unknown: global PCA is 0.58 at gap 0 and 0.47 at gap 1 in this sweep (full size, README)"}}
    - {quantity: "global PCA, field-trained, Table I", value: 0.68, unit: fraction, metric: "accuracy/global_pca/field"}
    - {quantity: "spin images, CAD-trained, Table IX (printed)", value: 0.46, unit: fraction, metric: "accuracy/spin_images/cad_gap1.00"}
    - {quantity: "spin images, field-trained, Table II", value: 0.66, unit: fraction, metric: "accuracy/spin_images/field"}
    - {quantity: "FPFH, CAD-trained, Table X (printed)", value: 0.41, unit: fraction, metric: "accuracy/fpfh/cad_gap1.00",
      why: {kind: open, text: "not established. Known: FPFH falls only from 0.66 (gap 0) to 0.58 (gap 1) in this sweep (full size), not to the paper's collapse; the paper's printed 0.41 disagrees with its Table X matrix (0.46; notes, risk 8)"}}
    - {quantity: "FPFH, field-trained, Table III", value: 0.66, unit: fraction, metric: "accuracy/fpfh/field",
      why: {kind: open, text: "not established. Known: our field segments are procedural objects (seeded variants, +/-15 % size variety) cut perfectly from ray-hit ids with the ground height known (stand_in_note), the paper's manually corrected real street segments; field-trained ICP, FPFH and spin images are above the paper at full size too, global PCA is not (README)"}}
    - {quantity: "Tables XII / V, ICP 2D symmetric, class-mean time ratio CAD / field (paper: 77% less time)",
       value: 0.237, metric: "time_ratio/icp_2d_eq2",
       note: "paper: 9.0 / 38.0 min summed over classes, Python on two different CPUs (2.6 vs 2.2 GHz)",
      why: {kind: protocol, text: "the paper's Tables V and XII were timed on different CPUs (notes, risk 10) and in Python; ours on one machine in C++ with ICP capped at 64 points, so only the direction (CAD faster) compares"}}
stand_in_note: >-
  Template ICP runs on 0.2 m voxels with at most 64 points per cloud and at most 10 ICP iterations
  (the paper aligned full segments and gives no iteration count or voxel size), to fit the nightly
  budget on 2 shared cores: with ~280 field templates per fold the six ICP rows cost ~90% of the
  field-trained run (ICP 3D the most; each Eq. 1 / Eq. 2 pair repeats the same alignment). The same
  caps in all three p03 files, so field- and CAD-trained numbers compare at equal ICP budget.
  Data as p03_field_trained / p03_cad_trained. The gap is one scalar g applied to three components at
  once: template scanner steps (geometric blend of the HDL-64E's 0.1728 x 0.425 deg and the clean
  0.1 x 0.1 deg grid), template range noise (2 cm x (1 - g)) and a per-class systematic size bias of the
  CAD models (g x up to +/-20%). Template distance (10 m), the 8-yaw protocol, no occlusion and the
  5 cm voxel down-sampling stay fixed at every g, so even g = 0 differs from field segments in viewpoint
  distribution and occlusion. Our gap is a stand-in for the paper's web-model-vs-Velodyne gap, whose
  size is unknown.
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
evaluation: {training: cad, folds: 4}
sweep:
  gap: [0.0, 0.25, 0.5, 0.75, 1.0]
  components: [shape, density, noise]
  field_reference: true
methods:
  - {label: global_pca, name: p03_global_pca}
  - {label: spin_images, name: p03_spin_images, params: {support_m: 5.0, keypoint_spacing_m: 0.3, max_keypoints: 64}}
  - {label: fpfh, name: p03_fpfh, params: {radius_m: 5.0, subsample_spacing_m: 0.3, max_keypoints: 64}}
  - {label: icp_2d_eq2, name: p03_template_icp, params: {alignment: icp_2d, residual: eq2_symmetric, voxel_leaf_m: 0.2, max_points: 64, max_iterations: 10}}
tables:
  - kind: time_ratio
    id: table_v_vs_xii_time_ratio
    title: "Tables V vs XII: ICP 2D symmetric, time per segment with the 43 CAD templates (gap 1) / with the field templates, per class (both conditions from this run)"
    methods: [icp_2d_eq2]
    field_condition: field
    cad_condition: cad_gap1.00
    paper_field_minutes:
      - [3.6, 3.0, 8.5, 17.6, 1.9, 1.7, 1.7]
    paper_cad_minutes:
      - [0.7, 0.6, 1.8, 4.6, 0.4, 0.5, 0.4]
    paper_field_templates: 251
    paper_cad_templates: 43
quick:
  field:
    class_counts: {car: 8, pedestrian: 4, tree: 4, building: 4, trunk: 4, pole: 4, traffic_sign: 4}
  sweep:
    gap: [0.0, 1.0]
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): half of each
# class's field segments (189 of 374 per gap value, every class, gap value and component kept): 95 %
# Wilson half-width <= 7.1 points per method and gap value.
default:
  field:
    class_counts: {car: 67, pedestrian: 24, tree: 26, building: 7, trunk: 16, pole: 25, traffic_sign: 24}
