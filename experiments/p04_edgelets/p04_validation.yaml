# Paper p04, the operating point of p04_edgelets (not a paper table): the validation sweep behind the eps
# 0.0628 and bin_margin 0.25 that Figs. 6-11 run (methods/README.md, the comments beside eps, bin_margin
# and view_camera_effects in p04_edgelets.h and p04_family.h).
#
# Protocol: p04_fig7's set-up (10 tools, 1-4 per 640x480 image at 0.5-1.1 m, 0-3 distractors, one occluder,
# blur and noise; alpha 8 = beta and greedy removal off, so the score sweep is the alpha sweep) on images of
# seed 1001, which no figure uses (fig7 seed 4, figs 6-11 seeds 6-11), with 20 hemisphere views per object.
# The values tried: eps 0.02 (the paper's value read as radians) and 0.0628 (0.02 pi: the value read in units
# of the orientation range pi), soft bins 0 (the paper's hard quantisation) and 0.25, the training views
# clean or with the test images' camera effects (the sweep). The criterion, fixed before the sweep: the
# mean over the objects of the detection rate at 1 FPPI (table operating_point; the metric
# rate_at_fppi_1_mean/<label>). The highest over both view settings is the operating point.
# Every combination of the three is run: a full 2 x 2 x 2 grid.
id: p04_validation
title: "p04 validation: the operating point of p04_edgelets (eps x soft bins x view camera effects, seed 1001)"
suite: nightly  # the choice of an operating point, not a paper table (README, "Three sizes")
task: p04_edgelet_detection
paper:
  citation: "Edgelet constellations for scalable detection of multiple texture-minimal objects (p04; title and authors not printed in our copy)"
  source: "Sec. IV (\"the edgelet length is set to 10 pixels and eps is set to 0.02\"); not a paper table"
stand_in_note: >-
  Validation of our detector's operating point, not a reproduction: the paper prints one eps (0.02, no unit) and
  no quantisation; its tools are real, ours procedural (datasets/procedural/cad_tools.cpp), as in p04_fig7.
protocol:
  sweep: {key: training.camera_effects, values: [true, false], name: view_effects,
          label: "training views with the test images' blur and noise",
          metrics: [rate_at_fppi_1_mean, ap_mean]}
seed: 1001
objects: [parts_box, plier, wood, driver, wrench, stapler, e_driver, charger, hammer, block]
distractors: [box, book, can, cylinder, mug, bottle]
training:
  views: {kind: hemisphere, count: 20, radius_m: 0.85, min_elevation_deg: 10}
  camera_effects: true
images: {count: 16, width: 640, height: 480, targets: [1, 4], distractors: [0, 3]}
scene: {num_occluders: 1}
evaluation: {iou_threshold: 0.5, fppi_points: [0.1, 0.5, 1], select_at_fppi: 1}
methods:
  - {name: p04_edgelets, label: eps_0_02_bins_0, params: {alpha: 8, greedy_removal: false, eps: 0.02, bin_margin: 0}}
  - {name: p04_edgelets, label: eps_0_02_bins_0_25, params: {alpha: 8, greedy_removal: false, eps: 0.02, bin_margin: 0.25}}
  - {name: p04_edgelets, label: eps_0_0628_bins_0, params: {alpha: 8, greedy_removal: false, eps: 0.0628, bin_margin: 0}}
  - {name: p04_edgelets, label: eps_0_0628_bins_0_25, params: {alpha: 8, greedy_removal: false, eps: 0.0628, bin_margin: 0.25}}
# CI smoke test: seconds; 4 tools, 6 views each (fewer give eps 0.02 no constellation), 2 images.
quick:
  objects: [plier, wood, driver, stapler]
  training: {views: {count: 6}}
  images: {count: 2, targets: [4, 4], distractors: [0, 1]}
# No `default:` block: the validation's 16 images (34 target occurrences) are its whole sample, already under
# the default suite's floor of 39, so it runs as written.
