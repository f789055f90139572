# Head-to-head example, surface reconstruction family (p14): the modified GNG with and without noise
# on the training points each epoch, on identical single views, view by view: the Wilcoxon
# signed-rank test on the surface errors (eps(G), Chamfer and Hausdorff distance to the true mesh),
# and the medians per category. There is no per-view correctness, so no McNemar test. README.md here.
id: h2h_p14_surface
title: "Head-to-head: modified GNG with vs without per-epoch noise, single Kinect views (errors to the true mesh)"
suite: nightly  # a head-to-head example, not one of the papers' tables
task: surface_reconstruction
paper:
  citation: "C. A. Mueller, N. Hochgeschwender, P. G. Ploeger: Surface Reconstruction with Growing Neural Gas (2011), methods only"
  source: "Head-to-head"
stand_in_note: >-
  The views of p14_fig5_epoch_noise (procedural cups and bowls, a ring of views at 35 degrees
  elevation, Kinect v1 noise, <= 1000 points) without its pictures. Both variants train on the same
  points of the same views; errors are against the true (noise-free) mesh.
seed: 14
dataset: {kind: procedural, categories: [cup, bowl], instances_per_category: 6}
view: {kind: yaw_ring, count: 10, elevation_deg: 35, radius_m: 1.0}
camera: {width: 640, height: 480}
max_points: 1000
noise: {model: kinect}
ground_truth: {enabled: true, coverage_tolerance_mm: 5}
methods:
  - name: p14_gng_modified
    label: no_epoch_noise
    params: {t_alpha_spacing: 0, max_epochs: 100, noise_each_epoch: false}
  - name: p14_gng_modified
    label: with_epoch_noise
    params: {t_alpha_spacing: 0, max_epochs: 100, noise_each_epoch: true}
head_to_head:
  errors: [eps_mm, chamfer_mm, hausdorff_mm]
  class: category
quick:
  dataset: {instances_per_category: 2}
  camera: {width: 320, height: 240}
# Size `default` (scripts/run.sh): as written (12 models).
default: {}
