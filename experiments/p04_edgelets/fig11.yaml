# Paper p04 Fig. 11 (Sec. IV-D): "Figure 11 is plotted from three video sequences, each starting with the object
# alone on the desktop then more objects are added. The detector is run at 5fps and the figure shows that the
# approach can tolerate clutter increased up to 70% of the edge pixels." Caption: "The average detection time as
# the percentage of clutter increases for different objects. Sample images from the 'wrench' sequence are shown."
#
# Protocol: three clips (the wrench, which the paper shows, and parts_box and plier, the first two of Fig. 5's
# list), each a table-top scene of the object and 8 distractors of which frame i shows the first
# round(8 i / (frames - 1)) (the object alone on frame 0), the camera circling the object by 30 degrees; every
# frame searched from scratch with the 10-object library under 200 ms (5 fps, line detector included). Clutter
# share of a frame: its Canny edge pixels off the object's visible mask over all of them (the 1-px boundary of
# the mask counts as the object's; p04_fig7's definition). Per 0.1-wide clutter bin: frames, the share with a
# correct detection of the object within the budget, the mean time to it. Claim: at 60-70 % clutter the object
# is still found in at least half of the frames (our reading of "can tolerate").
#
# MACHINE-BOUND: run with --threads 1 on an idle machine for figures to publish.
id: p04_fig11
title: "p04 Fig. 11: detection time and success vs clutter share at 5 fps, three clips"
task: p04_edgelet_timing
paper:
  citation: "Edgelet constellations for scalable detection of multiple texture-minimal objects (p04; title and authors not printed in our copy)"
  source: "Fig. 11, Sec. IV-D, abstract"
stand_in_note: >-
  The paper's three videos are real recordings in which objects are put on a desk one after another; ours are
  rendered clips of one scene whose distractors (household objects of 6 categories) appear one by one, a
  robot-head camera 0.5-1.1 m away circling the object, 640x480 with 0.7 px defocus and 2.55 grey levels of
  noise; training views as p04_fig7 (Fig. 5's 786 views). Clip length not given: 100 frames. The 200 ms are this
  machine's.
seed: 11
objects: [parts_box, plier, wood, driver, wrench, stapler, e_driver, charger, hammer, block]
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
  frames: 100
  seeds: 1
  clip: {distractors: 8, sweep_deg: 30, per_object: [wrench, parts_box, plier], add_distractors: true}
evaluation: {iou_threshold: 0.5, clutter_claim_low: 0.6, clutter_claim_high: 0.7}
methods:
  # eps and bin_margin: p04_fig7's operating point (methods/README.md, p04_edgelets.h), chosen on validation
  # images of another seed (1001) by the mean detection rate at 1 FPPI, never on these images. The paper sets eps
  # once for all of Sec. IV ("the edgelet length is set to 10 pixels and eps is set to 0.02"), so every p04 figure
  # runs the one detector; alpha and greedy removal stay the detector's (Sec. III-D; only Fig. 7 sweeps alpha).
  - {name: p04_edgelets, params: {eps: 0.0628, bin_margin: 0.25}}
tolerances: {}
timing_noise_ratio: 1.5
# CI smoke test: seconds; 6 views per object, 3 frames of the wrench's clip, 2 distractors appearing.
quick:
  training: {views: {count: 6}, paper_view_counts: false}
  budget: {frame_rates: [5], library_sizes: [10], frames: 3, seeds: 1, clip: {distractors: 2, sweep_deg: 30, per_object: [wrench], add_distractors: true}}
# Size `default` (criterion: README, "Three sizes"; p04's share of the default suite, issue 16): the three clips, 30
# of their 100 frames each (90 searches, the distractors still appearing from 0 to 8); the claim's 17 frames at
# 60-70 % clutter are under the floor of 39, so nothing more is cut. 9.5 CPU-s (47 s wall at --threads 2 on the
# shared machine, load ~11).
default:
  budget: {frame_rates: [5], library_sizes: [10], frames: 30, seeds: 1, clip: {distractors: 8, sweep_deg: 30, per_object: [wrench, parts_box, plier], add_distractors: true}}
