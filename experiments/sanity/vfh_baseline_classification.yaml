# Baseline (no paper table): PCL's VFH with nearest-neighbour matching on the procedural library,
# CAD-trained (noise-free renders of training instances), tested on held-out instances seen through
# the Kinect v1 noise model. It shows the classification family end to end and is the baseline
# the paper descriptors (p01 CVFH, p15 VOSCH) are compared against on identical data.
id: sanity_vfh_baseline_classification
title: "Baseline: PCL VFH + nearest neighbour, CAD-trained, held-out instances, Kinect noise"
suite: nightly  # a sanity check of the shared pieces, no paper table
task: classification
paper:
  citation: "Rusu, Bradski, Thibaux, Hsu: Fast 3D Recognition and Pose Using the Viewpoint Feature Histogram, IROS 2010 (method only; no table reproduced)"
  source: "Baseline"
stand_in_note: >-
  Procedural models (seeded size/proportion variants) stand in for real object instances; held-out
  variants of a category test generalisation to unseen instances. Test views get the Kinect v1 noise
  model (Nguyen 2012 axial/lateral noise, 1/8 px disparity quantisation, dropouts); training views
  are noise-free CAD renders, as in the CAD-trained papers.
seed: 1
dataset:
  kind: procedural
  categories: [can, box, book, mug, bowl, bottle, cone, torus]
  instances_per_category: 4
  train_instances: 2
train_views: {kind: icosahedron_vertices, level: 1, radius_m: 1.0}
test_views: {kind: icosahedron_vertices, level: 0, radius_m: 1.0}
camera: {width: 640, height: 480}
noise: {model: kinect}
methods:
  - name: pcl_vfh_nn
tolerances:
  accuracy/pcl_vfh_nn: 0.0
  macro_f1/pcl_vfh_nn: 0.0
quick:
  dataset:
    categories: [can, box, mug, torus]
    instances_per_category: 3
  camera: {width: 320, height: 240}
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): one held-out
# instance per class instead of two (8 classes x 1 instance x 12 views = 96 test views, 95 % Wilson
# half-width <= 9.8 points; the floor is 93), training (2 instances per class) as written. At the floor
# it still takes over 60 s (README, Measured).
default:
  dataset: {instances_per_category: 3}
