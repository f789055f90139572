# Head-to-head example, p15 turntable family: the paper's descriptors with the subspace method (LSM)
# and PCL's VFH with nearest neighbour on identical turntable views, view by view in the paper's
# leave-one-out protocol: accuracy with McNemar's exact test per pair (Holm over the pairs) and the
# accuracy per object. README.md here.
id: h2h_p15_turntable
title: "Head-to-head: GRSD2 vs C3-HLAC vs VOSCH (LSM) vs VFH (NN), turntable leave-one-out"
suite: nightly  # a head-to-head example, not one of the papers' tables
task: p15_turntable
paper:
  citation: "Kanezaki, Marton, Pangercic, Harada, Kuniyoshi, Beetz, Rusu: Voxelized Shape and Color Histograms for RGB-D, IROS 2011 Workshop on Active Semantic Perception (methods only)"
  source: "Head-to-head"
stand_in_note: >-
  A smaller object database than p15_table2 (8 procedural categories, 2 variants, two colour
  look-alikes, no YCB models), turntable views every 30 degrees with Kinect depth and colour noise
  (the colour camera model as in p15_table2: real Kinect colour is what the paper's descriptors saw). Every method
  classifies the same views, trained on the same views minus the left-out angle.
seed: 1
database:
  procedural:
    categories: [cylinder, can, ball, box, book, mug, bowl, bottle]
    variants: 2
  lookalikes:
    - {base: box_00, permutation: gbr}
    - {base: can_00, permutation: gbr}
turntable: {step_deg: 30, elevation_deg: 40, radius_m: 0.8, width: 640, height: 480, noise: kinect, rgb_noise: kinect}
protocol:
  leave_out: angle
  loo_angle_stride: 1
methods:
  - {name: p15_grsd2_lsm, label: grsd2_lsm, descriptor: GRSD2, classifier: LSM, params: {pca_dims: 0, subspace_dims: 10}}
  - {name: p15_c3hlac_lsm, label: c3hlac_lsm, descriptor: C3-HLAC, classifier: LSM, params: {pca_dims: 100, subspace_dims: 50}}
  - {name: p15_vosch_lsm, label: vosch_lsm, descriptor: VOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 50}}
  - {name: pcl_vfh_nn, label: vfh_nn, descriptor: VFH, classifier: NN}
head_to_head:
  correct: correct_loo
  class: truth
quick:
  database:
    procedural:
      categories: [can, box, mug]
      variants: 1
    lookalikes:
      - {base: box_00, permutation: gbr}
  turntable: {step_deg: 90, width: 160, height: 120}
  protocol:
    loo_angle_stride: 2
# Size `default` (scripts/run.sh): as written (18 objects x 12 angles).
default: {}
