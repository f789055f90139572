# Paper p04, Sec. III-C / IV: the constellation size n and the sensitivity of the detector to eps and to the number
# of fixed paths kept.
#
# The paper: "We set the number of edgelets in each constellation to 5 based on preliminary tests. Shorter tuples
# have a higher chance of hallucinating detections while longer tuples decrease the recall" (Sec. III-C), and it
# shows the constellations found with eps = 0.01, 0.015, 0.02 (Sec. III-B's figure) and keeps "up to 6 paths from
# 100 randomly chosen". No numbers are printed: the two claims are checked, the sweeps are recorded.
#
# Protocol: p04_fig7's test images (seed 4: 10 tools, 1-4 per 640x480 image at 0.5-1.1 m, 0-3 distractors, one
# occluder, blur and noise) and training views. Unlike Fig. 7 (alpha permissive, greedy removal off, for a score
# sweep), the detector runs as it detects in Figs. 8-11: its own acceptance E < alpha (alpha 4) and greedy removal
# on, so every returned box is a detection and the claims read pooled counts over all images and objects:
#   precision = true_positives / detections ("hallucinating": n = 4 against n = 5),
#   recall    = true_positives / targets    (n = 6 against n = 5).
# Every variant is p04_edgelets at the operating point (eps 0.0628, soft bins 0.25; methods/README.md) with one
# parameter changed. eps is ours in radians: the paper's 0.01 / 0.015 / 0.02 read in units of the orientation
# range pi (as the operating point reads its 0.02) are 0.0314 / 0.0471 / 0.0628.
id: p04_sweeps
title: "p04 Sec. III-C: constellation size n = 4 / 5 / 6 (hallucination vs recall), eps and the number of paths kept"
task: p04_edgelet_detection
paper:
  citation: "Edgelet constellations for scalable detection of multiple texture-minimal objects (p04; title and authors not printed in our copy)"
  source: "Sec. III-C (n = 5 from preliminary tests; up to 6 of 100 paths), Sec. III-B (eps 0.01, 0.015, 0.02)"
  claims:
    - id: shorter_tuples_hallucinate
      statement: "Sec. III-C: shorter tuples have a higher chance of hallucinating detections (precision of n = 5 above n = 4)"
      higher: {name: "n = 5", successes: true_positives/n_5, n: detections/n_5}
      than: {name: "n = 4", successes: true_positives/n_4, n: detections/n_4}
    - id: longer_tuples_lose_recall
      statement: "Sec. III-C: longer tuples decrease the recall (recall of n = 5 above n = 6)"
      higher: {name: "n = 5", successes: true_positives/n_5, n: targets/n_5}
      than: {name: "n = 6", successes: true_positives/n_6, n: targets/n_6}
stand_in_note: >-
  As p04_fig7: the paper's ten objects are real tools photographed in real clutter; ours are procedural textureless
  models of the same names (datasets/procedural/cad_tools.cpp) rendered with OSMesa, test images seeded table-top
  scenes. The paper's preliminary tests behind n = 5 are not described (data, measure), so the claims are read on
  Fig. 7's images with the pooled precision and recall of the detector at its own acceptance threshold.
seed: 4
objects: [parts_box, plier, wood, driver, wrench, stapler, e_driver, charger, hammer, block]
distractors: [box, book, can, cylinder, mug, bottle]
training:
  views: {kind: hemisphere, count: 20, radius_m: 0.85, min_elevation_deg: 10}  # count: without paper_view_counts
  paper_view_counts: true
images: {count: 100, width: 640, height: 480, targets: [1, 4], distractors: [0, 3]}
scene: {num_occluders: 1}
evaluation: {iou_threshold: 0.5, fppi_points: [0.1, 0.5, 1]}
methods:
  - {name: p04_edgelets, label: n_4, params: {n: 4, eps: 0.0628, bin_margin: 0.25}}
  - {name: p04_edgelets, label: n_5, params: {n: 5, eps: 0.0628, bin_margin: 0.25}}
  - {name: p04_edgelets, label: n_6, params: {n: 6, eps: 0.0628, bin_margin: 0.25}}
  - {name: p04_edgelets, label: eps_0_0314, params: {eps: 0.0314, bin_margin: 0.25}}
  - {name: p04_edgelets, label: eps_0_0471, params: {eps: 0.0471, bin_margin: 0.25}}
  - {name: p04_edgelets, label: paths_1, params: {paths_kept: 1, eps: 0.0628, bin_margin: 0.25}}
  - {name: p04_edgelets, label: paths_2, params: {paths_kept: 2, eps: 0.0628, bin_margin: 0.25}}
  - {name: p04_edgelets, label: paths_3, params: {paths_kept: 3, eps: 0.0628, bin_margin: 0.25}}
  - {name: p04_edgelets, label: paths_4, params: {paths_kept: 4, eps: 0.0628, bin_margin: 0.25}}
  - {name: p04_edgelets, label: paths_5, params: {paths_kept: 5, eps: 0.0628, bin_margin: 0.25}}
# CI smoke test: seconds; 4 tools, 3 views each, 2 small images, the three n variants.
quick:
  objects: [plier, wood, driver, stapler]
  training: {views: {count: 3}, paper_view_counts: false}
  images: {count: 2, width: 320, height: 240, targets: [4, 4], distractors: [0, 1]}
  methods:
    - {name: p04_edgelets, label: n_4, params: {n: 4, eps: 0.0628, bin_margin: 0.25}}
    - {name: p04_edgelets, label: n_5, params: {n: 5, eps: 0.0628, bin_margin: 0.25}}
    - {name: p04_edgelets, label: n_6, params: {n: 6, eps: 0.0628, bin_margin: 0.25}}
# Size `default` (README, "Three sizes, two suites"; p04's share of the default suite): the paper's two claims only,
# i.e. the three n variants (the eps and path sweeps, which the paper prints no claim for, run at full size); 4 views
# per object (the training database's floor) and 18 of the 100 images, the fewest with 39 or more targets (39: the
# recall proportions have a Wilson half-width <= 15 points at p = 0.5; the precision proportions rest on the boxes
# returned).
default:
  training: {views: {count: 4}, paper_view_counts: false}
  images: {count: 18}
  methods:
    - {name: p04_edgelets, label: n_4, params: {n: 4, eps: 0.0628, bin_margin: 0.25}}
    - {name: p04_edgelets, label: n_5, params: {n: 5, eps: 0.0628, bin_margin: 0.25}}
    - {name: p04_edgelets, label: n_6, params: {n: 6, eps: 0.0628, bin_margin: 0.25}}
