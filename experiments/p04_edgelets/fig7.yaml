# Paper p04 Fig. 7: "FPPI versus Detection rate for the tools dataset": per object, the detection rate
# (PASCAL overlap, IoU >= 0.5) against false positives per image over 100 test images with 1-4 of the ten
# tools, the acceptance threshold (alpha) swept. The curve here is the sweep over the detections' scores
# (experiments/evaluators/fppi_metrics.h), the same curve as an alpha sweep when a detector's score is monotone
# in its cost. Greedy removal of explained edgelets is a detector param (off for this figure in the paper).
#
# THE DETECTOR IS A STAND-IN: this file runs OpenCV template matching ("opencv_template_matching", multi-scale
# ZNCC over the training views) through the family. The edgelet-constellation detector ("p04_edgelets",
# methods/p04_edgelets/, score -E) is a change of the `methods:` entry, with alpha permissive and
# greedy_removal false (Fig. 7's protocol) so the score sweep is the alpha sweep.
id: p04_fig7
title: "p04 Fig. 7: per-object FPPI vs detection rate, 10 textureless tools (template-matching stand-in detector)"
task: p04_edgelet_detection
paper:
  citation: "Edgelet constellations for scalable detection of multiple texture-minimal objects (p04; title and authors not printed in our copy)"
  source: "Fig. 7, Fig. 5 (views, occurrences), Sec. IV-A"
  published:
    - {quantity: "Fig. 7: driver, detection rate at 1 FPPI (curve only; the paper: 'very low recall')", unit: "fraction", metric: "rate_at_fppi_1/driver/template_matching"}
    - {quantity: "Fig. 7: wood, detection rate at 1 FPPI (curve only; the paper: 'high false positive rate')", unit: "fraction", metric: "rate_at_fppi_1/wood/template_matching"}
    - {quantity: "Fig. 7: plier, detection rate at 1 FPPI (curve only; among the best with e-driver, wrench, stapler)", unit: "fraction", metric: "rate_at_fppi_1/plier/template_matching"}
stand_in_note: >-
  The paper's ten objects are real tools photographed in real clutter; ours are procedural textureless models
  of the same names (datasets/procedural/cad_tools.cpp, one albedo each, typical real sizes), rendered with
  OSMesa. Training views: a Fibonacci hemisphere above 10 degrees elevation at 0.85 m (full size: Fig. 5's
  72-111 views per object, 786 in all), each cut to the object's box on a grey background. Test images:
  seeded 640x480 table-top scenes with 1-4 of the tools at 0.5-1.1 m from a robot-head camera, 0-3 household
  distractors (one of them occluding the first target where present), 0.7 px defocus and Gaussian noise of
  2.55 grey levels. The occurrence counts are not matched to Fig. 5 (targets are drawn uniformly). The
  detector is OpenCV template matching, a stand-in for the edgelet detector, so these curves are not the
  paper's method.
seed: 4
objects: [parts_box, plier, wood, driver, wrench, stapler, e_driver, charger, hammer, block]
distractors: [box, book, can, cylinder, mug, bottle]
training:
  views: {kind: hemisphere, count: 20, radius_m: 0.85, min_elevation_deg: 10}  # count: without paper_view_counts
  paper_view_counts: true
images: {count: 100, width: 640, height: 480, targets: [1, 4], distractors: [0, 3]}
scene: {num_occluders: 1}
evaluation: {iou_threshold: 0.5, fppi_points: [0.1, 0.5, 1], pictures: {images: 2, detections: 5}}
methods:
  - name: opencv_template_matching
    label: template_matching
    # Scales 0.75-1.7 cover the test distances 0.5-1.1 m against the 0.85 m views; a permissive min_score so
    # the score sweep spans the whole curve (the threshold is what the curve varies); 2 peaks per template.
    params: {min_score: 0.3, scale_min: 0.75, scale_max: 1.7, scale_steps: 4, max_per_template: 2}
quick:
  objects: [plier, wood, driver]
  training: {views: {count: 3}, paper_view_counts: false}
  images: {count: 2, width: 320, height: 240, targets: [3, 3], distractors: [0, 1]}
  methods:
    - name: opencv_template_matching
      label: template_matching
      params: {min_score: 0.3, scale_min: 0.75, scale_max: 1.7, scale_steps: 2, max_per_template: 2}
# Size `default` (criterion: README, "Three sizes"): every object kept, 6 views per object instead of Fig. 5's
# counts and 12 of the 100 images, so template matching (linear in templates x scales x images) stays near 60 s.
default:
  training: {views: {count: 6}, paper_view_counts: false}
  images: {count: 12}
