# Paper p04 Fig. 7: "FPPI versus Detection rate for the tools dataset": per object, the detection rate
# (PASCAL overlap, IoU >= 0.5) against false positives per image over 100 test images with 1-4 of the ten
# tools, the acceptance threshold (alpha) swept. The curve here is the sweep over the detections' scores
# (experiments/evaluators/fppi_metrics.h): the edgelet detector's score is -E (Eq. 3), so with alpha
# permissive (8 = beta, no cost is above it) and greedy removal off (Fig. 7's protocol, Sec. IV-A) the score
# sweep is the alpha sweep. OpenCV template matching ("opencv_template_matching", multi-scale ZNCC over the
# same training views) is a baseline row on the same images.
id: p04_fig7
title: "p04 Fig. 7: per-object FPPI vs detection rate, 10 textureless tools (edgelet constellations; template-matching baseline)"
task: p04_edgelet_detection
paper:
  citation: "Edgelet constellations for scalable detection of multiple texture-minimal objects (p04; title and authors not printed in our copy)"
  source: "Fig. 7, Fig. 5 (views, occurrences), Sec. IV-A"
  published:
    - {quantity: "Fig. 7: driver, detection rate at 1 FPPI (curve only; the paper: 'very low recall')", unit: "fraction", metric: "rate_at_fppi_1/driver/edgelets",
       why: {kind: stand_in, text: "no value printed: compare the order of the objects, not rates; our tools are procedural extrusions of ~20-100 edgelets a view (recall_stages), the paper's real tools photographed"}}
    - {quantity: "Fig. 7: wood, detection rate at 1 FPPI (curve only; the paper: 'high false positive rate')", unit: "fraction", metric: "rate_at_fppi_1/wood/edgelets",
       why: {kind: stand_in, text: "no value printed: compare the order of the objects, not rates; our tools are procedural extrusions of ~20-100 edgelets a view (recall_stages), the paper's real tools photographed"}}
    - {quantity: "Fig. 7: plier, detection rate at 1 FPPI (curve only; among the best with e-driver, wrench, stapler)", unit: "fraction", metric: "rate_at_fppi_1/plier/edgelets",
       why: {kind: stand_in, text: "no value printed: compare the order of the objects, not rates; our tools are procedural extrusions of ~20-100 edgelets a view (recall_stages), the paper's real tools photographed"}}
  claims:
    - id: plier_beats_driver
      statement: "Sec. IV-A, Fig. 7: very low recall for the driver; the plier among the best (detection rate at 1 FPPI)"
      higher: {name: "plier", successes: found_at_fppi_1/plier/edgelets, n: occurrences/plier/edgelets}
      than: {name: "driver", successes: found_at_fppi_1/driver/edgelets, n: occurrences/driver/edgelets}
    - id: stapler_beats_driver
      statement: "Sec. IV-A, Fig. 7: very low recall for the driver; the stapler among the best (detection rate at 1 FPPI)"
      higher: {name: "stapler", successes: found_at_fppi_1/stapler/edgelets, n: occurrences/stapler/edgelets}
      than: {name: "driver", successes: found_at_fppi_1/driver/edgelets, n: occurrences/driver/edgelets}
stand_in_note: >-
  The paper's ten objects are real tools photographed in real clutter; ours are procedural textureless models
  of the same names (datasets/procedural/cad_tools.cpp, one albedo each, typical real sizes), rendered with
  OSMesa. Training views: a Fibonacci hemisphere above 10 degrees elevation at 0.85 m (full size: Fig. 5's
  72-111 views per object, 786 in all), each cut to the object's box on a grey background (without the test
  images' blur and noise: validation preferred clean views, p04_family.h). Test images: seeded 640x480 table-top scenes with 1-4 of
  the tools at 0.5-1.1 m from a robot-head camera, 0-3 household distractors (one of them occluding the first
  target where present), 0.7 px defocus and Gaussian noise of 2.55 grey levels. The occurrence counts are not
  matched to Fig. 5 (targets are drawn uniformly). A view of our tools holds 20-100 edgelets (the
  recall_stages table), so at the paper's eps read as 0.02 rad a view holds almost no constellation of a
  fixed path; the detector's eps and soft bins are its operating point chosen on validation images of another
  seed (methods/README.md), never on these.
seed: 4
objects: [parts_box, plier, wood, driver, wrench, stapler, e_driver, charger, hammer, block]
distractors: [box, book, can, cylinder, mug, bottle]
training:
  views: {kind: hemisphere, count: 20, radius_m: 0.85, min_elevation_deg: 10}  # count: without paper_view_counts
  paper_view_counts: true
images: {count: 100, width: 640, height: 480, targets: [1, 4], distractors: [0, 3]}
scene: {num_occluders: 1}
evaluation: {iou_threshold: 0.5, fppi_points: [0.1, 0.5, 1], pictures: {images: 2, detections: 5}, recall_stages: true}
methods:
  - name: p04_edgelets
    label: edgelets
    # alpha 8 = beta (every verified match is a detection; the score sweep is the alpha sweep), greedy removal
    # off (Fig. 7); eps and bin_margin: the validated operating point (methods/README.md, p04_edgelets).
    params: {alpha: 8, greedy_removal: false, eps: 0.0628, bin_margin: 0.25}
  - name: opencv_template_matching
    label: template_matching
    # Scales 0.75-1.7 cover the test distances 0.5-1.1 m against the 0.85 m views; a permissive min_score so
    # the score sweep spans the whole curve (the threshold is what the curve varies); 2 peaks per template.
    params: {min_score: 0.3, scale_min: 0.75, scale_max: 1.7, scale_steps: 4, max_per_template: 2}
quick:
  objects: [plier, wood, driver, stapler]
  training: {views: {count: 3}, paper_view_counts: false}
  images: {count: 2, width: 320, height: 240, targets: [4, 4], distractors: [0, 1]}
  methods:
    - name: p04_edgelets
      label: edgelets
      params: {alpha: 8, greedy_removal: false, eps: 0.0628, bin_margin: 0.25}
    - name: opencv_template_matching
      label: template_matching
      params: {min_score: 0.3, scale_min: 0.75, scale_max: 1.7, scale_steps: 2, max_per_template: 2}
# Size `default` (criterion: README, "Three sizes"; p04's share of the default suite, issue 16): every object and
# both methods kept; 4 views per object (the training database's floor) instead of Fig. 5's counts, and 12 of the 100
# images (29 target occurrences, 2-4 per object: each object's detection rate has a Wilson half-width of 35-41
# points; the paper's own sample, 149 occurrences over 10 objects, is also under the floor of 39 per object, and the
# images were not cut further). 18 CPU-s (28 s wall at --threads 2 on the shared machine, load ~11).
default:
  training: {views: {count: 4}, paper_view_counts: false}
  images: {count: 12}
