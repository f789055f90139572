# Paper p04 Fig. 8 (Sec. IV-B, "Expected framerate"): "We ran the detector at multiple frames per second on a
# 300 frames video sequence containing 6 out of our 10 objects with surrounding clutter. In this case each frame
# is analysed from scratch ... Figure 8 plots the recall and precision as the frame rate increases from 1 to
# 17fps ... Detection can achieve above 50% recall at about 7fps while searching for the 10 textureless objects.
# The same performance can be achieved at 11fps when searching for a single object."
#
# Protocol: one clip, a table-top scene with the first 6 objects listed below and 3 distractors, the camera
# circling target 0 by 30 degrees over the frames (p04_timing.h, ClipCameraPoses); every frame searched from
# scratch with the 10-object library and with a one-object library (the frame's focus object: clip object
# i mod 6 on frame i, so each of the 6 is searched alone on a sixth of the frames). Per frame rate f the budget
# is 1000 / f ms for the whole frame, the line detector included. One search per (frame, library) under the
# largest budget (1 s) gives every smaller budget's result: the matches accepted within it (the search's pair
# order does not depend on the budget, which only ends it). Recall: the library's objects visible in the frame
# (>= 10 % of them) with a correct detection (label, IoU >= 0.5); precision: correct / all detections.
#
# MACHINE-BOUND: run with --threads 1 on an idle machine for figures to publish.
id: p04_fig8
title: "p04 Fig. 8: recall and precision vs per-frame budget 1000/f ms, f = 1..17, 10- and 1-object libraries"
task: p04_edgelet_timing
paper:
  citation: "Edgelet constellations for scalable detection of multiple texture-minimal objects (p04; title and authors not printed in our copy)"
  source: "Fig. 8, Sec. IV-B, Sec. V"
  published:
    - {quantity: "Sec. IV-B: frame rate with 50 % recall, 10 objects", value: 7, unit: "fps", metric: "fps_at_recall/objects=10",
       why: {kind: stand_in, text: "recall never reaches 50 % at any budget (1 object 0.34 at 1 fps, 10 objects 0.23): the procedural tools' views hold 20-100 edgelets (p04_fig7's recall_stages), the paper's photographed tools more; rates are this machine's, not a 2011 laptop's"}}
    - {quantity: "Sec. IV-B: frame rate with 50 % recall, 1 object", value: 11, unit: "fps", metric: "fps_at_recall/objects=1",
       why: {kind: stand_in, text: "recall never reaches 50 % at any budget (1 object 0.34 at 1 fps, 10 objects 0.23): the procedural tools' views hold 20-100 edgelets (p04_fig7's recall_stages), the paper's photographed tools more; rates are this machine's, not a 2011 laptop's"}}
    - {quantity: "Sec. V: 50 % chance of detection under clutter within 140 ms (10 objects)", value: 140, unit: "ms", metric: "ms_at_recall/objects=10",
       why: {kind: stand_in, text: "recall never reaches 50 % (0.23 at 1 fps with 10 objects): the procedural tools' views hold 20-100 edgelets (p04_fig7's recall_stages)"}}
    - {quantity: "Sec. IV-B: budget ratio 10 vs 1 objects at 50 % recall (11 / 7 fps)", value: 1.571, unit: "ratio", metric: "budget_ratio",
       why: {kind: open, text: "undefined until both libraries reach 50 % recall at some budget"}}
stand_in_note: >-
  The paper's clip is a real 300-frame video of 6 of its 10 tools among clutter; ours is rendered: the first 6
  objects below (Fig. 5's order) and 3 household distractors on a table, a robot-head camera 0.5-1.1 m from the
  first object circling it by 30 degrees over the clip, 640x480 with 0.7 px defocus and 2.55 grey levels of
  noise; training views as p04_fig7 (Fig. 5's 786 hemisphere views). Times are this machine's, not the paper's
  2.53 GHz laptop's. The detector is p04_edgelets at p04_fig7's operating point
  (eps 0.0628, soft bins 0.25; the `methods:` comment).
seed: 8
objects: [parts_box, plier, wood, driver, wrench, stapler, e_driver, charger, hammer, block]
distractors: [box, book, can, cylinder, mug, bottle]
training:
  views: {kind: hemisphere, count: 20, radius_m: 0.85, min_elevation_deg: 10}
  paper_view_counts: true
images: {width: 640, height: 480}
# A table large enough for 6 tools and 3 distractors without overlap (a choice: the default 1.2 x 0.8 m table
# fails placement for 9 objects).
scene: {table_size_x_m: 1.6, table_size_y_m: 1.0}
mode: budget
budget:
  frame_rates: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]
  library_sizes: [1, 10]
  frames: 300
  seeds: 1
  clip: {objects: 6, distractors: 3, sweep_deg: 30}
  recall_claims: [{library_size: 10, frame_rate: 7}, {library_size: 1, frame_rate: 11}]
evaluation: {iou_threshold: 0.5, recall_level: 0.5}
methods:
  # eps and bin_margin: p04_fig7's operating point (methods/README.md, p04_edgelets.h), chosen on validation
  # images of another seed (1001) by the mean detection rate at 1 FPPI, never on these images. The paper sets eps
  # once for all of Sec. IV ("the edgelet length is set to 10 pixels and eps is set to 0.02"), so every p04 figure
  # runs the one detector; alpha and greedy removal stay the detector's (Sec. III-D; only Fig. 7 sweeps alpha).
  - {name: p04_edgelets, params: {eps: 0.0628, bin_margin: 0.25}}
tolerances: {}
timing_noise_ratio: 1.5
# CI smoke test: seconds; 6 views per object, 2 frames of 2 objects and a distractor, 2 frame rates.
quick:
  training: {views: {count: 6}, paper_view_counts: false}
  budget:
    frame_rates: [7, 11]
    library_sizes: [1, 10]
    frames: 2
    seeds: 1
    clip: {objects: 2, distractors: 1, sweep_deg: 30}
    recall_claims: [{library_size: 10, frame_rate: 7}, {library_size: 1, frame_rate: 11}]
# Size `default` (criterion: README, "Three sizes"; p04's share of the default suite, issue 16): every frame rate
# and both libraries; 120 of the 300 frames: the one-object arm scores ~0.8 targets a frame (100 in 120 frames,
# half-width <= 9.6 points at p = 0.5), the ten-object arm ~600 (<= 4 points). Not cut further: p04's six files
# fit their 110 CPU-s with it. 27 CPU-s (40 s wall at --threads 2 on the shared machine, load ~7).
default:
  budget:
    frame_rates: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]
    library_sizes: [1, 10]
    frames: 120
    seeds: 1
    clip: {objects: 6, distractors: 3, sweep_deg: 30}
    recall_claims: [{library_size: 10, frame_rate: 7}, {library_size: 1, frame_rate: 11}]
