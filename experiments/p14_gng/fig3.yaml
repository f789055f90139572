# Paper p14 Fig. 3: mean (a) and standard deviation (b) of eps(G) (Eq. 1) over the retraining epochs, over
# 7 categories x 10 instances of single partial Kinect views with at most 1000 points; and the run time per
# cloud (Sec. IV-B: "the average response time is about 115 ms" over those 70 clouds).
# Three method entries: the modified GNG run for a fixed 100 epochs (t_alpha off) for the curves, the
# modified GNG with its own stopping rule eps(G) < t_alpha (the run time the paper reports), and
# Fritzke's GNG (Algorithm 1) for comparison.
id: p14_fig3_eps_over_epochs
title: "p14 Fig. 3: eps(G) mean and std over epochs, 7 categories x 10 instances; run time per cloud"
task: surface_reconstruction
paper:
  citation: "C. A. Mueller, N. Hochgeschwender, P. G. Ploeger: Surface Reconstruction with Growing Neural Gas (2011)"
  source: "Fig. 3, Sec. IV-B (run time)"
  published:
    - {quantity: "Sec. IV-B: average response time per cloud, 70 clouds (7 categories x 10)", value: 115, unit: "ms", metric: "reconstruct_ms_mean/p14_gng_modified", note: "paper hardware not stated (2011); ours one trial per worker thread, see provenance",
      why: {kind: protocol, text: "a time on the paper's 2011 machine, which it does not name; ours is this machine (one trial per worker thread)"}}
    - {quantity: "Issue goal: modified GNG on 1000 points to eps < t_alpha, one core", value: 50, unit: "ms", metric: "reconstruct_ms_mean/p14_gng_modified", note: "the issue's speed goal, not a paper number",
      why: {kind: protocol, text: "not a paper number: the issue's upper bound of 50 ms, met"}}
    - {quantity: "Fig. 3(a): mean eps(G) after 1 epoch (curve only, no printed value)", unit: "m", metric: "eps_g@e001/gng_modified_100_epochs"}
    - {quantity: "Fig. 3(a): mean eps(G) after 100 epochs (curve only, no printed value)", unit: "m", metric: "eps_g@e100/gng_modified_100_epochs"}
stand_in_note: >-
  The paper's 70 clouds are real Kinect segments (at most 1000 points) of 10 real instances of each of
  cup, can, box, bottle, bowl, plate and ball. Ours: 10 seeded procedural variants per category
  (datasets/procedural), each rendered once at 640x480 from 1.0 m at 35 degrees elevation (variant v from
  yaw 36 v degrees), with the Kinect v1 noise model, reduced to at most 1000 random points. The paper
  prints Fig. 3 only as curves without a unit on eps(G); ours is in metres. Run time: wall time of
  Reconstruct per cloud on this machine, with the run's worker threads sharing the cores (see provenance).
seed: 14
dataset: {kind: procedural, categories: [cup, can, box, bottle, bowl, plate, ball], instances_per_category: 10}
view: {kind: yaw_ring, count: 10, elevation_deg: 35, radius_m: 1.0}
camera: {width: 640, height: 480}
max_points: 1000
noise: {model: kinect}
trace_epochs: [1, 2, 3, 4, 5, 6, 8, 10, 12, 15, 20, 25, 30, 40, 50, 60, 70, 80, 90, 100]
methods:
  - name: p14_gng_modified
    label: gng_modified_100_epochs
    params: {t_alpha_spacing: 0, max_epochs: 100}
  - name: p14_gng_modified
  - name: p14_gng_fritzke
quick:
  dataset: {categories: [cup, box, ball], instances_per_category: 2}
  camera: {width: 320, height: 240}
  trace_epochs: [1, 2, 5, 10, 20, 100]
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): as written (7
# categories x 10 instances); it runs in under 60 s (README, Measured).
default: {}
