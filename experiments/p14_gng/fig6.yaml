# Paper p14 Fig. 6: robustness to heavy input noise. The cup's cloud "with extensive noise" and the
# network after 100 epochs; the paper shows the picture only ("the topology of the neurons is still
# similar"). We add isotropic Gaussian noise of increasing sigma to the Kinect-noised points and report
# eps(G) and the error against the true surface, with a picture at each level.
id: p14_fig6_heavy_noise
title: "p14 Fig. 6: the cup under heavy input noise: pictures, eps(G) and ground-truth error"
task: surface_reconstruction
paper:
  citation: "C. A. Mueller, N. Hochgeschwender, P. G. Ploeger: Surface Reconstruction with Growing Neural Gas (2011)"
  source: "Fig. 6"
  published:
    - {quantity: "Fig. 6: eps(G) after 100 epochs on the heavily noised cup (no value printed)", unit: "m", metric: "eps_g_final/added_sigma_mm=8/p14_gng_modified"}
    - {quantity: "Fig. 6: Chamfer distance to the true surface at sigma 8 mm (beyond the paper)", unit: "mm", metric: "chamfer_mm/added_sigma_mm=8/p14_gng_modified"}
    - {quantity: "Fig. 6: accuracy (mean distance to the true surface) of the GNG at sigma 8 mm (beyond the paper)", unit: "mm", metric: "accuracy_mm/added_sigma_mm=8/p14_gng_modified"}
    - {quantity: "Fig. 6: accuracy of the noisy input points themselves at sigma 8 mm (beyond the paper)", unit: "mm", metric: "accuracy_mm/added_sigma_mm=8/input_points"}
    - {quantity: "Fig. 6: accuracy of pcl_greedy_projection at sigma 8 mm (beyond the paper)", unit: "mm", metric: "accuracy_mm/added_sigma_mm=8/pcl_greedy_projection"}
stand_in_note: >-
  The paper does not say how much noise "extensive" is; its Fig. 6 cloud looks like centimetre-scale
  scatter on a cup. We add isotropic Gaussian noise of sigma 0, 2, 4, 8 and 12 mm per axis to the
  Kinect-noised points of the nominal procedural cup (cup_00 of Fig. 4, 1000 points), grow the modified
  GNG for 100 epochs (t_alpha off, as in the paper), and score the network's triangles against the true
  cup's visible surface. The row "input_points" scores the noisy input points themselves against the
  same surface (what no denoising gives), and pcl_greedy_projection is a standard triangulation of them.
seed: 14
dataset: {kind: procedural, categories: [cup], instances_per_category: 1}
view: {kind: yaw_ring, count: 1, elevation_deg: 35, radius_m: 1.0}
camera: {width: 640, height: 480}
max_points: 1000
noise: {model: kinect, added_sigma_mm: [0, 2, 4, 8, 12]}
ground_truth: {enabled: true, coverage_tolerance_mm: 5, score_input: true}
pictures: {methods: [p14_gng_modified], width: 480, height: 360, yaw_deg: 35, points: true}
methods:
  - name: p14_gng_modified
    params: {t_alpha_spacing: 0, max_epochs: 100}
  - name: pcl_greedy_projection
quick:
  camera: {width: 320, height: 240}
  pictures: {width: 240, height: 180}
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): as written (one
# cup, 5 noise levels); it runs in under 60 s (README, Measured).
default: {}
