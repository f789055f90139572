# Beyond paper p04: OpenCV's LINE-2D and LINEMOD (cv::linemod, Hinterstoisser et al. 2011 / 2012: quantised
# colour gradients, spread and matched through response maps; LINEMOD adds quantised depth normals), the
# texture-less template detector of the same years, beside the edgelet constellations and plain template
# matching on identical data: p04_fig7's images (seed 4) and training views, scored as Fig. 7 (VOC AP at IoU
# 0.5, FPPI vs detection rate) with the time per 640x480 frame.
#
# Settings, chosen without these images: each detector's score threshold low enough for the score sweep to
# span its whole curve (edgelets alpha 8 with greedy removal off, as in Fig. 7; template matching 0.3; LINE-2D
# 60 %: a random 63-feature template reaches ~55-65 % on cluttered images, so lower only adds noise matches);
# the same scale range for the two template methods, 0.75-1.7 in 4 steps (the test distances 0.5-1.1 m against
# the 0.85 m views). LINEMOD's depth is the renderer's clean depth of the test image (no Kinect noise), which
# favours it: a row, not a claim.
id: p04_linemod
title: "p04 beyond the paper: LINE-2D / LINEMOD (cv::linemod) vs edgelet constellations vs template matching on Fig. 7's images"
suite: nightly  # a detector the paper does not run (README, "Three sizes, two suites")
task: p04_edgelet_detection
paper:
  citation: "Edgelet constellations for scalable detection of multiple texture-minimal objects (p04; title and authors not printed in our copy)"
  source: "beyond the paper (issue 20, linemod.yaml); the data of Fig. 7"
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
evaluation: {iou_threshold: 0.5, fppi_points: [0.1, 0.5, 1]}
methods:
  - {name: p04_edgelets, label: edgelets, params: {alpha: 8, greedy_removal: false, eps: 0.0628, bin_margin: 0.25}}
  - {name: opencv_linemod, label: line2d, params: {min_similarity: 60, scale_min: 0.75, scale_max: 1.7, scale_steps: 4}}
  - {name: opencv_linemod, label: linemod_depth,
     params: {modalities: color_gradient_depth_normal, min_similarity: 60, scale_min: 0.75, scale_max: 1.7, scale_steps: 4}}
  - {name: opencv_template_matching, label: template_matching,
     params: {min_score: 0.3, scale_min: 0.75, scale_max: 1.7, scale_steps: 4, max_per_template: 2}}
# CI smoke test: seconds; 4 tools, 3 views each, 2 small images.
quick:
  objects: [plier, wood, driver, stapler]
  training: {views: {count: 3}, paper_view_counts: false}
  images: {count: 2, width: 320, height: 240, targets: [4, 4], distractors: [0, 1]}
# Size `default` (README, "Three sizes, two suites": a nightly file, <= 60 s): p04_fig7's default sample, 4 views
# per object (the training database's floor) and 12 of the 100 images (29 target occurrences).
default:
  training: {views: {count: 4}, paper_view_counts: false}
  images: {count: 12}
