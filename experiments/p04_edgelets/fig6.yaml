# Paper p04 Fig. 6 (Sec. IV): "due to the initial random order of pairs of test edgelets, and pursuing one path
# from each pair, detection performance can vary between runs. This is illustrated in Figure 6 which shows the
# results from 5 runs on a single image ... In the figure, the block was detected in 4 out of 5 runs while the
# stapler was detected in 3 out of 5." Caption: "Five runs on a single image (limited to 200ms)."
#
# Protocol: one cluttered image (a table-top scene with the first 6 objects listed below, the block and the
# stapler among them, and 3 distractors), the 10-object library, 5 seeded searches under 200 ms for the frame,
# the line detector included (the p04_edgelet_timing family's budget mode with one frame at 5 fps). Per object:
# the runs with a correct detection of it (label, IoU >= 0.5).
#
# MACHINE-BOUND: run with --threads 1 on an idle machine for figures to publish.
id: p04_fig6
title: "p04 Fig. 6: five seeded runs on one cluttered image under 200 ms"
task: p04_edgelet_timing
paper:
  citation: "Edgelet constellations for scalable detection of multiple texture-minimal objects (p04; title and authors not printed in our copy)"
  source: "Fig. 6, Sec. IV"
  published:
    - {quantity: "Fig. 6: block detected in runs (of 5)", value: 4, unit: "runs", metric: "found_runs/block/objects=10/fps=5",
       why: {kind: stand_in, text: "at the validated operating point no object of this rendered image is found in 200 ms (searches end on the budget); one rendered image of procedural tools of 20-100 edgelets a view, not the paper's photograph; the 200 ms are this machine's"}}
    - {quantity: "Fig. 6: stapler detected in runs (of 5)", value: 3, unit: "runs", metric: "found_runs/stapler/objects=10/fps=5",
       why: {kind: stand_in, text: "at the validated operating point no object of this rendered image is found in 200 ms (searches end on the budget); one rendered image of procedural tools of 20-100 edgelets a view, not the paper's photograph; the 200 ms are this machine's"}}
stand_in_note: >-
  The paper's image is a photograph of its tools in clutter; ours is one rendered table-top scene (seeded) with
  the block, the stapler and 4 more of the tools (Fig. 5's order) among 3 household distractors, 640x480 from a
  robot-head camera, 0.7 px defocus and 2.55 grey levels of noise; training views as p04_fig7 (Fig. 5's 786
  views). The 200 ms are this machine's, not the paper's 2.53 GHz laptop's. The detector is p04_edgelets at
  p04_fig7's operating point (eps 0.0628, soft bins 0.25; the `methods:` comment).
seed: 6
# The block and the stapler first (the two objects the paper reports), then Fig. 5's order.
objects: [block, stapler, parts_box, plier, wood, driver, wrench, e_driver, charger, hammer]
distractors: [box, book, can, cylinder, mug, bottle]
training:
  views: {kind: hemisphere, count: 20, radius_m: 0.85, min_elevation_deg: 10}
  paper_view_counts: true
images: {width: 640, height: 480}
scene: {table_size_x_m: 1.6, table_size_y_m: 1.0}  # room for 9 objects (as p04_fig8)
mode: budget
budget:
  frame_rates: [5]
  library_sizes: [10]
  frames: 1
  seeds: 5
  clip: {objects: 6, distractors: 3, sweep_deg: 0}
evaluation: {iou_threshold: 0.5}
methods:
  # eps and bin_margin: p04_fig7's operating point (methods/README.md, p04_edgelets.h), chosen on validation
  # images of another seed (1001) by the mean detection rate at 1 FPPI, never on these images. The paper sets eps
  # once for all of Sec. IV ("the edgelet length is set to 10 pixels and eps is set to 0.02"), so every p04 figure
  # runs the one detector; alpha and greedy removal stay the detector's (Sec. III-D; only Fig. 7 sweeps alpha).
  - {name: p04_edgelets, params: {eps: 0.0628, bin_margin: 0.25}}
tolerances: {}
timing_noise_ratio: 1.5
# CI smoke test: seconds; 6 views per object, the block and the stapler and a distractor, 2 seeds.
quick:
  training: {views: {count: 6}, paper_view_counts: false}
  budget: {frame_rates: [5], library_sizes: [10], frames: 1, seeds: 2, clip: {objects: 2, distractors: 1, sweep_deg: 0}}
# No `default:` block: the file as written (the paper's one image and 5 runs) takes 6 CPU-s (37 s wall at --threads 2
# on the shared machine, load ~11), within p04's share of the default suite (issue 16).
