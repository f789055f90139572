# Baseline curve (no paper table): how PCL's VFH + nearest neighbour degrades as isotropic Gaussian
# depth noise grows, with 3-fold cross-validation over instances. It exercises the generic protocol
# (protocol.sweep + protocol.folds, experiments/protocols/) end to end: one variant per (sigma, fold),
# pooled confusion matrices per sigma, a per-fold table and an accuracy-vs-sigma line chart.
id: sanity_vfh_noise_sweep
title: "Baseline: PCL VFH + nearest neighbour vs Gaussian depth noise (3-fold over instances)"
suite: nightly  # a sanity check of the shared pieces, no paper table
task: classification
paper:
  citation: "Rusu, Bradski, Thibaux, Hsu: Fast 3D Recognition and Pose Using the Viewpoint Feature Histogram, IROS 2010 (method only; no table reproduced)"
  source: "Baseline curve"
stand_in_note: >-
  Procedural models (seeded size/proportion variants) stand in for real object instances; each fold
  of instances is held out once and tested on renders with isotropic Gaussian depth noise of the
  swept sigma (the Kinect model's Gaussian mode), while training views are noise-free CAD renders.
seed: 1
dataset:
  kind: procedural
  categories: [can, box, book, mug, bowl, bottle]
  instances_per_category: 3
train_views: {kind: icosahedron_vertices, level: 1, radius_m: 1.0}
test_views: {kind: icosahedron_vertices, level: 0, radius_m: 1.0}
camera: {width: 320, height: 240}
noise: {model: gaussian, sigma_mm: 0.0}
methods:
  - name: pcl_vfh_nn
protocol:
  folds: 3
  sweep:
    key: noise.sigma_mm
    name: sigma_mm
    label: "Gaussian depth noise sigma (mm)"
    values: [0.0, 2.0, 5.0, 10.0, 20.0]
quick:
  dataset:
    categories: [can, box, mug, torus]
  camera: {width: 160, height: 120}
  protocol:
    sweep:
      values: [0.0, 5.0, 20.0]
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): as written; it
# runs in under 60 s (README, Measured).
default: {}
