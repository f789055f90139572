# Paper p04 Fig. 9 (Sec. IV-B): "Figure 9 reports a histogram of the number of frames between correct detections
# when running at 5fps. For each video, the object to be detected was present in all frames, either in full-view
# or partially occluded. This was tested for all the 10 objects, and an average of 65% of detections were found
# within 3 processed-frames from a previous correct detection. This goes up to 86% for the plier and drops to 33%
# for the driver." (The caption says "five objects"; the text, all 10: ours runs all 10.)
#
# Protocol: one clip per object: the object, 3 distractors (one of them placed between the object and the first
# camera, so the object is partly occluded over part of the clip), the camera circling the object by 30 degrees;
# every frame searched from scratch with the 10-object library under 200 ms (5 fps, the line detector included).
# Per object: the frames with a correct detection of it, the gaps between consecutive ones (1 = the next frame),
# and the share of gaps of at most 3 frames; the paper's 65 % is read as the mean of the objects' shares.
#
# MACHINE-BOUND: run with --threads 1 on an idle machine for figures to publish.
id: p04_fig9
title: "p04 Fig. 9: frames between correct detections at 5 fps, one clip per object"
task: p04_edgelet_timing
paper:
  citation: "Edgelet constellations for scalable detection of multiple texture-minimal objects (p04; title and authors not printed in our copy)"
  source: "Fig. 9, Sec. IV-B"
  published:
    - {quantity: "Sec. IV-B: detections within 3 processed frames of the previous correct one, mean over the 10 objects", value: 0.65, unit: "fraction", metric: "gap_within_mean/objects=10/fps=5",
       why: {kind: stand_in, text: "rendered clips of procedural tools (20-100 edgelets a view), the paper's real videos: 5 of the 10 clips have a detection, 3 of them two or more, so the mean rests on 3-4 objects; 16 of 300 frames a clip at this size"}}
    - {quantity: "Sec. IV-B: plier", value: 0.86, unit: "fraction", metric: "gap_within/plier/objects=10/fps=5",
       why: {kind: stand_in, text: "rendered clip of a procedural plier: found in 8 of 16 frames at this size, every gap within 3 frames"}}
    - {quantity: "Sec. IV-B: driver", value: 0.33, unit: "fraction", metric: "gap_within/driver/objects=10/fps=5",
       why: {kind: stand_in, text: "the procedural driver is never found (as in p04_fig7 and p04_fig10): no gap to measure"}}
stand_in_note: >-
  The paper's ten videos are real recordings of each tool on a desk; ours are rendered clips: the tool and 3
  household distractors (one occluding it in the first camera) on a table, a robot-head camera 0.5-1.1 m away
  circling the tool by 30 degrees over the clip, 640x480 with 0.7 px defocus and 2.55 grey levels of noise;
  training views as p04_fig7 (Fig. 5's 786 views). The clips' length is not given by the paper: 300 frames, as
  Fig. 8's video. The 200 ms are this machine's.
seed: 9
objects: [parts_box, plier, wood, driver, wrench, stapler, e_driver, charger, hammer, block]
distractors: [box, book, can, cylinder, mug, bottle]
training:
  views: {kind: hemisphere, count: 20, radius_m: 0.85, min_elevation_deg: 10}
  paper_view_counts: true
images: {width: 640, height: 480}
scene: {num_occluders: 1}
mode: budget
budget:
  frame_rates: [5]
  library_sizes: [10]
  frames: 300
  seeds: 1
  clip: {distractors: 3, sweep_deg: 30, per_object: [parts_box, plier, wood, driver, wrench, stapler, e_driver, charger, hammer, block]}
evaluation: {iou_threshold: 0.5, gap_within_frames: 3}
methods:
  # eps and bin_margin: p04_fig7's operating point (methods/README.md, p04_edgelets.h), chosen on validation
  # images of another seed (1001) by the mean detection rate at 1 FPPI, never on these images. The paper sets eps
  # once for all of Sec. IV ("the edgelet length is set to 10 pixels and eps is set to 0.02"), so every p04 figure
  # runs the one detector; alpha and greedy removal stay the detector's (Sec. III-D; only Fig. 7 sweeps alpha).
  - {name: p04_edgelets, params: {eps: 0.0628, bin_margin: 0.25}}
tolerances: {}
timing_noise_ratio: 1.5
# CI smoke test: seconds; 6 views per object, 3 frames of the plier's and the driver's clips.
quick:
  training: {views: {count: 6}, paper_view_counts: false}
  budget: {frame_rates: [5], library_sizes: [10], frames: 3, seeds: 1, clip: {distractors: 1, sweep_deg: 30, per_object: [plier, driver]}}
# Size `default` (criterion: README, "Three sizes"; p04's share of the default suite, issue 16): all 10 clips, 16 of
# their 300 frames each (160 searches; the gaps' shares rest on 0-10 gaps per object, under the floor of 39, so
# nothing more is cut; recall 0.2 at the operating point). 14 CPU-s (67 s wall at --threads 2 on the shared
# machine, load ~11).
default:
  budget: {frame_rates: [5], library_sizes: [10], frames: 16, seeds: 1, clip: {distractors: 3, sweep_deg: 30, per_object: [parts_box, plier, wood, driver, wrench, stapler, e_driver, charger, hammer, block]}}
