# Head-to-head example, classification family: three global descriptors with nearest-neighbour
# matching on identical views (the sanity baseline's data), compared view by view. The report's
# head-to-head section gives each method's accuracy with its 95 % interval, the accuracy per class and
# McNemar's exact test for every pair (Holm-adjusted over the three pairs). See README.md here.
id: h2h_classification
title: "Head-to-head: VFH vs CVFH vs ESF (nearest neighbour), CAD-trained, held-out instances, Kinect noise"
suite: nightly  # a head-to-head example, not one of the papers' tables
task: classification
paper:
  citation: "Methods of p01 (Aldoma et al. 2011: CVFH; PCL's ESF) and Rusu et al. IROS 2010 (VFH); no paper table"
  source: "Head-to-head"
stand_in_note: >-
  The data of sanity_vfh_baseline_classification: procedural models (seeded size/proportion variants)
  stand in for real object instances, held-out variants test generalisation, test views get the Kinect
  v1 noise model, training views are noise-free CAD renders. Every method sees the same views.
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
  - name: p01_cvfh_nn
  - name: p01_esf_nn
head_to_head:
  correct: correct
  class: truth
quick:
  dataset:
    categories: [can, box, mug, torus]
    instances_per_category: 3
  camera: {width: 320, height: 240}
# Size `default` (scripts/run.sh): as written (8 classes x 2 held-out instances x 12 views = 192 views).
default: {}
