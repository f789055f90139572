# Paper p14 Fig. 5: the cup's network after 100 epochs without and with the per-epoch Gaussian noise of
# Algorithm 2 step 17 (the paper: nodes 97 -> 107, edges 158 -> 237, "the triangulation is more
# distinctive" with noise). Both runs last exactly 100 epochs (t_alpha off), as in the paper.
id: p14_fig5_epoch_noise
title: "p14 Fig. 5: nodes and edges after 100 epochs without and with per-epoch input noise"
task: surface_reconstruction
paper:
  citation: "C. A. Mueller, N. Hochgeschwender, P. G. Ploeger: Surface Reconstruction with Growing Neural Gas (2011)"
  source: "Fig. 5, Sec. IV-B"
  published:
    - {quantity: "Fig. 5 nodes after 100 epochs, without per-epoch noise", value: 97, unit: "neurons", metric: "nodes/no_epoch_noise", note: "paper: one cup; ours: mean over 10 cups",
      why: {kind: open, text: "not established (issue 19 lists it open). Known: the paper does not give t_gamma, which sets the network size; ours (10 h) was calibrated on synthetic spheres and planes to 103-130 neurons per 1000 points (p14_gng.h) and gives ~154 on the cups; edges follow the nodes"}}
    - {quantity: "Fig. 5 nodes after 100 epochs, with per-epoch noise", value: 107, unit: "neurons", metric: "nodes/with_epoch_noise", note: "paper: one cup; ours: mean over 10 cups",
      why: {kind: open, text: "not established (issue 19 lists it open). Known: the paper does not give t_gamma, which sets the network size; ours (10 h) was calibrated on synthetic spheres and planes to 103-130 neurons per 1000 points (p14_gng.h) and gives ~154 on the cups; edges follow the nodes"}}
    - {quantity: "Fig. 5 edges after 100 epochs, without per-epoch noise", value: 158, unit: "edges", metric: "edges/no_epoch_noise",
      why: {kind: open, text: "not established (issue 19 lists it open). Known: the paper does not give t_gamma, which sets the network size; ours (10 h) was calibrated on synthetic spheres and planes to 103-130 neurons per 1000 points (p14_gng.h) and gives ~154 on the cups; edges follow the nodes"}}
    - {quantity: "Fig. 5 edges after 100 epochs, with per-epoch noise", value: 237, unit: "edges", metric: "edges/with_epoch_noise",
      why: {kind: open, text: "not established (issue 19 lists it open). Known: the paper does not give t_gamma, which sets the network size; ours (10 h) was calibrated on synthetic spheres and planes to 103-130 neurons per 1000 points (p14_gng.h) and gives ~154 on the cups; edges follow the nodes"}}
    - {quantity: "Fig. 5 triangles (3-cliques), without per-epoch noise (not printed)", unit: "triangles", metric: "triangles/no_epoch_noise"}
    - {quantity: "Fig. 5 triangles (3-cliques), with per-epoch noise (not printed; 'more distinctive')", unit: "triangles", metric: "triangles/with_epoch_noise"}
stand_in_note: >-
  The paper shows one real Kinect cup view (Fig. 1, left); we grow the two networks on 10 procedural cups
  (cup_00 is the nominal one of Fig. 4), each one Kinect-noised 640x480 view from 1.0 m at 35 degrees,
  reduced to 1000 random points, and report the means (per-cup values in results.csv). The per-epoch
  noise is the method's noise_sigma_spacing (10% of the cloud's mean point spacing, our reading of the
  paper's "10% Gaussian noise"; see methods/p14_gng/p14_gng.h). The neuron count depends on t_gamma,
  which the paper does not give; the method's default was chosen to give networks of about the paper's
  size, so the node counts are not an independent check, but the change from no noise to noise is.
seed: 14
dataset: {kind: procedural, categories: [cup], instances_per_category: 10}
view: {kind: yaw_ring, count: 10, elevation_deg: 35, radius_m: 1.0}
camera: {width: 640, height: 480}
max_points: 1000
noise: {model: kinect}
ground_truth: {enabled: true, coverage_tolerance_mm: 5}
pictures: {methods: [no_epoch_noise, with_epoch_noise], width: 360, height: 270, yaw_deg: 35, points: false}
methods:
  - name: p14_gng_modified
    label: no_epoch_noise
    params: {t_alpha_spacing: 0, max_epochs: 100, noise_each_epoch: false}
  - name: p14_gng_modified
    label: with_epoch_noise
    params: {t_alpha_spacing: 0, max_epochs: 100, noise_each_epoch: true}
quick:
  dataset: {instances_per_category: 2}
  camera: {width: 320, height: 240}
  pictures: {width: 200, height: 150}
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): as written (10
# cups); it runs in under 60 s (README, Measured).
default: {}
