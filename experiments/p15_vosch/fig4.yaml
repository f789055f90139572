# Paper p15, Fig. 4: classification of 49 synthetic objects (7 shapes x 7 colours) under Gaussian
# noise, one training example per object, with and without random rotations of the test data.
id: p15_fig4
title: "p15 Fig. 4: accuracy vs. simulated noise, GRSD2 / C3-HLAC / ConVOSCH / VOSCH with LSM and SVM"
task: p15_synthetic_noise
paper:
  citation: "Kanezaki, Marton, Pangercic, Harada, Kuniyoshi, Beetz, Rusu: Voxelized Shape and Color Histograms for RGB-D, IROS 2011 Workshop on Active Semantic Perception"
  source: "Fig. 4"
  published:
    - quantity: "Fig. 4: GRSD2 accuracy cap (blind to colour: at most 1 of 7 colours per shape)"
      value: 14.2857
      unit: "%"
      metric: "accuracy_pct/grsd2_lsm/rotation=none"
      note: "the paper prints no curve values; the cap 1/7 is its Sec. VI-B statement. Compare with the GRSD2 rows."
    - quantity: "Fig. 4: VOSCH outperforms all other descriptors (LSM and SVM)"
      value: null
      unit: "%"
      note: "a claim, checked in tables/fig4_claims.csv"
    - quantity: "Fig. 4: LSM slightly better than SVM at low noise, superseded by SVM as noise increases"
      value: null
      unit: "%"
      note: "a claim, checked per descriptor and rotation in tables/fig4_lsm_vs_svm.csv"
stand_in_note: >-
  The paper's 49 synthetic objects are not published. Ours are analytic shapes of household size
  (cylinder r 3.5 cm h 12 cm, cube 8 cm, cone r 5 cm h 12 cm, a single-sided 20 cm square plane,
  sphere r 5 cm, torus R 6 cm r 2 cm, and the die as the 8 cm cube with 1 cm rounded edges, same
  colour, no pips) in 7 uniform colours, sampled uniformly by area. Sizes are the paper's: 19,124
  points per cloud (Table I's mean) and 5 test examples per object, noise level and rotation
  condition (4900 test clouds x 8 methods); each cloud is voxelised once for all eight methods
  (descriptor_cache). Every example is a fresh surface sampling plus isotropic Gaussian noise on
  each coordinate (AddIsotropicNoise); the single training example per object is noise-free and not
  rotated; "random" draws a uniform rotation per test example. LSM: d = 50 (GRSD2 uncompressed),
  c = 3 (paper Sec. VI-B); SVM: the paper's gamma and C (the methods' defaults).
seed: 1
dataset:
  shapes: [cylinder, cube, cone, plane, sphere, torus, die]
  colours: [red, orange, yellow, green, cyan, blue, purple]
  points_per_object: 19124
protocol:
  examples_per_object: 5
  sigmas_mm: [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0]
  rotations: [none, random]
methods:
  - {name: p15_grsd2_lsm, label: grsd2_lsm, descriptor: GRSD2, classifier: LSM, params: {pca_dims: 0, subspace_dims: 3}}
  - {name: p15_c3hlac_lsm, label: c3hlac_lsm, descriptor: C3-HLAC, classifier: LSM, params: {pca_dims: 50, subspace_dims: 3}}
  - {name: p15_convosch_lsm, label: convosch_lsm, descriptor: ConVOSCH, classifier: LSM, params: {pca_dims: 50, subspace_dims: 3}}
  - {name: p15_vosch_lsm, label: vosch_lsm, descriptor: VOSCH, classifier: LSM, params: {pca_dims: 50, subspace_dims: 3}}
  - {name: p15_grsd2_svm, label: grsd2_svm, descriptor: GRSD2, classifier: SVM}
  - {name: p15_c3hlac_svm, label: c3hlac_svm, descriptor: C3-HLAC, classifier: SVM}
  - {name: p15_convosch_svm, label: convosch_svm, descriptor: ConVOSCH, classifier: SVM}
  - {name: p15_vosch_svm, label: vosch_svm, descriptor: VOSCH, classifier: SVM}
quick:
  dataset:
    shapes: [cube, sphere, die]
    colours: [red, blue]
    points_per_object: 1500
  protocol:
    examples_per_object: 1
    sigmas_mm: [0.5, 5.0]
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): 1 of the 5
# test examples per object, noise level and rotation condition (980 test clouds: 49 per method, noise
# level and rotation, 95 % Wilson half-width <= 13.5 points), every shape, colour, noise level and
# method kept; 1 is the smallest, so it runs at the floor. It measured 149 CPU-s (527 s wall on the
# shared machine) at --threads 2; p15 is over its 110 CPU-s share at the floor.
default:
  protocol: {examples_per_object: 1}
