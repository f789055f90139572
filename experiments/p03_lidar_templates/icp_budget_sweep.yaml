# Paper p03 leaves the template-ICP budget unspecified (no voxel size, no iteration count, full segments
# aligned). The experiments cap ICP at 64 points per cloud and 10 iterations to fit a nightly budget; this
# sweep shows how much that cap moves the paper's headline cell (ICP 2D + symmetric residual, CAD-trained,
# Table XI / XIII) so the choice is visible instead of hidden.
id: p03_icp_budget_sweep
title: "p03 unspecified setting: ICP 2D + Eq. 2 accuracy (CAD templates) vs the ICP point cap"
suite: nightly  # a study beyond the paper's own tables (README, "Three sizes")
task: p03_lidar_classification
paper:
  citation: "Can a 3D Classifier Be Trained Without Field Samples? (ICRA 2011 workshop era; authors not printed in our copy)"
  source: "Table XI (ICP 2D, symmetric residual), a setting the paper does not give"
  published:
    - {quantity: "Table XI, ICP 2D, symmetric residual (Eq. 2), full segments", value: 0.73, unit: fraction, metric: "accuracy/icp_2d_eq2@max_points=200"}
stand_in_note: >-
  Sweep of the ICP point cap (32 / 64 / 120 / 200 points per cloud after 0.2 m voxels, 10 iterations)
  on the CAD-trained protocol below; the paper aligned whole segments, so its value is drawn at the
  largest cap. Everything else as cad_trained.yaml:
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
  - {label: icp_2d_eq2, name: p03_template_icp, params: {alignment: icp_2d, residual: eq2_symmetric, voxel_leaf_m: 0.2, max_points: 64, max_iterations: 10}}
protocol:
  sweep:
    key: methods[0].params.max_points
    name: max_points
    label: "ICP point cap per cloud (after 0.2 m voxels)"
    values: [32, 64, 120, 200]
quick:
  field:
    class_counts: {car: 8, pedestrian: 4, tree: 4, building: 4, trunk: 4, pole: 4, traffic_sign: 4}
  cad:
    templates:
      car: {models: 1, views: 4}
      pedestrian: {models: 1, views: 4}
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): as written (374
# segments per point cap); it runs in under 60 s (README, Measured).
default: {}
