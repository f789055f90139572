# Paper p14 Fig. 4: one cup's network after i = 1, 5, 10, 20, 30, 50, 100 epochs of retraining, with
# eps(G) (Eq. 1) and a picture of the network at each i. Each i is its own run with max_epochs = i on
# the same cloud and seed (the run at i is the first i epochs of the run at 100: the GNG's draws do not
# depend on max_epochs), t_alpha disabled so every run lasts exactly i epochs.
id: p14_fig4_cup_epochs
title: "p14 Fig. 4: one cup, eps(G) and the grown network after 1-100 epochs"
task: surface_reconstruction
paper:
  citation: "C. A. Mueller, N. Hochgeschwender, P. G. Ploeger: Surface Reconstruction with Growing Neural Gas (2011)"
  source: "Fig. 4"
  published:
    - {quantity: "Fig. 4(a) eps(G) after i = 1", value: 0.082, unit: "paper: none; ours: m", metric: "eps_g_final/p14_gng_modified@max_epochs=1", note: "unit not given by the paper; ours is metres (Eq. 1 on a cloud in metres)",
      why: {kind: protocol, text: "the paper prints eps(G) without a unit; ours is in metres (Eq. 1 on a cloud in metres), so the numbers do not compare, only the shape of the curve"}}
    - {quantity: "Fig. 4(b) eps(G) after i = 5", value: 0.05, unit: "paper: none; ours: m", metric: "eps_g_final/p14_gng_modified@max_epochs=5",
      why: {kind: protocol, text: "the paper prints eps(G) without a unit; ours is in metres (Eq. 1 on a cloud in metres), so the numbers do not compare, only the shape of the curve"}}
    - {quantity: "Fig. 4(c) eps(G) after i = 10", value: 0.045, unit: "paper: none; ours: m", metric: "eps_g_final/p14_gng_modified@max_epochs=10",
      why: {kind: protocol, text: "the paper prints eps(G) without a unit; ours is in metres (Eq. 1 on a cloud in metres), so the numbers do not compare, only the shape of the curve"}}
    - {quantity: "Fig. 4(d) eps(G) after i = 20", value: 0.043, unit: "paper: none; ours: m", metric: "eps_g_final/p14_gng_modified@max_epochs=20",
      why: {kind: protocol, text: "the paper prints eps(G) without a unit; ours is in metres (Eq. 1 on a cloud in metres), so the numbers do not compare, only the shape of the curve"}}
    - {quantity: "Fig. 4(e) eps(G) after i = 30", value: 0.041, unit: "paper: none; ours: m", metric: "eps_g_final/p14_gng_modified@max_epochs=30",
      why: {kind: protocol, text: "the paper prints eps(G) without a unit; ours is in metres (Eq. 1 on a cloud in metres), so the numbers do not compare, only the shape of the curve"}}
    - {quantity: "Fig. 4(f) eps(G) after i = 50", value: 0.04, unit: "paper: none; ours: m", metric: "eps_g_final/p14_gng_modified@max_epochs=50",
      why: {kind: protocol, text: "the paper prints eps(G) without a unit; ours is in metres (Eq. 1 on a cloud in metres), so the numbers do not compare, only the shape of the curve"}}
    - {quantity: "Fig. 4(g) eps(G) after i = 100", value: 0.041, unit: "paper: none; ours: m", metric: "eps_g_final/p14_gng_modified@max_epochs=100",
      why: {kind: protocol, text: "the paper prints eps(G) without a unit; ours is in metres (Eq. 1 on a cloud in metres), so the numbers do not compare, only the shape of the curve"}}
    - {quantity: "Fig. 4(a) eps(G) after i = 1, relative to the cloud's bounding-box diagonal", value: 0.082, unit: "fraction of diagonal", metric: "eps_rel/p14_gng_modified@max_epochs=1", note: "a hypothesis only: IF the paper's cloud was scaled to unit size, its eps would be this",
      why: {kind: open, text: "the paper's unit is not established: as a fraction of the bounding-box diagonal (this row's hypothesis) ours is still 6.6x below the paper, as metres 41x"}}
    - {quantity: "Fig. 4(g) eps(G) after i = 100, relative to the cloud's bounding-box diagonal", value: 0.041, unit: "fraction of diagonal", metric: "eps_rel/p14_gng_modified@max_epochs=100", note: "a hypothesis only (see above)",
      why: {kind: open, text: "the paper's unit is not established: as a fraction of the bounding-box diagonal (this row's hypothesis) ours is still 4x below the paper"}}
stand_in_note: >-
  The paper's cup is one real Kinect view (Fig. 1, left) of at most 1000 points; ours is the nominal
  procedural cup (cup_00) rendered at 640x480 from 1.0 m at 35 degrees elevation, with the Kinect v1
  noise model (Nguyen 2012 axial/lateral noise, 1/8 px disparity quantisation, dropouts), reduced to
  1000 random points. The paper prints eps(G) without a unit; our eps(G) is in metres. A mean
  neuron-to-nearest-point distance of 4-8 cm is impossible on a cup-sized cloud in metres (the cup is
  about 8 cm across), so the paper's values are in some other unit or scale (not stated): only the
  shape of the curve (fast drop in the first epochs, then flat after ~30) is comparable, not the values.
  eps_rel (eps over the cloud's bounding-box diagonal) is shown as one guess at a unit-free scale.
  The network at each i is a separate run of i epochs (identical to the first i epochs of the 100-epoch run).
seed: 14
dataset: {kind: procedural, categories: [cup], instances_per_category: 1}
view: {kind: yaw_ring, count: 1, elevation_deg: 35, radius_m: 1.0}
camera: {width: 640, height: 480}
max_points: 1000
noise: {model: kinect}
# One variant per i (protocol.sweep): the paper's values above are drawn dashed on the sweep's charts.
protocol:
  sweep:
    key: "methods[0].params.max_epochs"
    values: [1, 5, 10, 20, 30, 50, 100]
    label: "epochs of retraining i"
    metrics: [eps_g_final, eps_mm, eps_rel, nodes, edges, triangles, chamfer_mm]
trace_epochs: [1, 2, 3, 5, 10, 20, 30, 50, 100]
ground_truth: {enabled: true, coverage_tolerance_mm: 5}
pictures: {methods: [p14_gng_modified], width: 480, height: 360, yaw_deg: 35, points: true}
methods:
  - name: p14_gng_modified
    params: {t_alpha_spacing: 0, max_epochs: 100}  # max_epochs: set per variant by protocol.sweep
quick:
  camera: {width: 320, height: 240}
  pictures: {width: 240, height: 180}
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): as written (one
# cup, 7 retraining budgets); it runs in under 60 s (README, Measured).
default: {}
