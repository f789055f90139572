# Paper p04's detectors on real Kinect images (beyond the paper; issue 20, osd_real.yaml): the cylindric-object
# scenes of the modified Object Segmentation Database (mOSD, Richtsfeld et al.; learn 33-44, the odd ones
# published: <data root>/osd/learn). The detectors learn the ground-truth objects of one scene (each object one
# view: its segment on grey, cut to its box) and detect in the other five. The database does not name its
# objects across scenes, so detection is class-agnostic: a box is right where it covers any object at IoU 0.5
# (VOC AP and the detection rate at FPPI points of the one class "osd_object").
# Settings as on the rendered Fig. 7 images (p04_fig7): edgelets at the operating point (eps 0.0628, soft bins
# 0.25) with alpha 8 and greedy removal off so the score sweep spans the curve; LINE-2D at 60 %; template
# matching at 0.3; the template methods at scales 0.8-1.25 (the objects stand 0.8-1.3 m from the camera in every
# scene, so one scene's views are within a quarter of the others' sizes).
id: p04_osd_real
title: "p04 on real Kinect images: mOSD cylindric scenes, trained on learn33, detected in learn35-43 (class-agnostic)"
suite: nightly  # real data beyond the paper's figures (README, "Three sizes, two suites")
task: p04_edgelet_detection
paper:
  citation: "Edgelet constellations for scalable detection of multiple texture-minimal objects (p04; title and authors not printed in our copy)"
  source: "beyond the paper (issue 20, osd_real.yaml); mOSD, Richtsfeld et al. 2012"
stand_in_note: >-
  Real Kinect v1 RGB-D scenes (mOSD learn 33-43, 640x480) replace the paper's photographs of its ten tools: the
  objects are cans, cups and boxes of other scenes of the database, not texture-minimal tools, and their views come
  from one real scene instead of a viewing hemisphere. The database labels objects per scene only, so the
  detectors' labels are not scored (class-agnostic detection).
seed: 1
osd: {split: learn, train: [33], test: [35, 37, 39, 41, 43]}
evaluation: {iou_threshold: 0.5, fppi_points: [0.1, 0.5, 1], pictures: {images: 2, detections: 5}}
methods:
  - {name: p04_edgelets, label: edgelets, params: {alpha: 8, greedy_removal: false, eps: 0.0628, bin_margin: 0.25}}
  - {name: opencv_linemod, label: line2d, params: {min_similarity: 60, scale_min: 0.8, scale_max: 1.25, scale_steps: 3}}
  - {name: opencv_template_matching, label: template_matching,
     params: {min_score: 0.3, scale_min: 0.8, scale_max: 1.25, scale_steps: 3, max_per_template: 2}}
# CI smoke test: seconds; one test scene, no pictures.
quick:
  osd: {split: learn, train: [33], test: [35]}
  evaluation: {iou_threshold: 0.5, fppi_points: [0.1, 0.5, 1]}
# No `default:` block: the five test scenes are the whole sample (README, "Three sizes, two suites": a nightly
# file, <= 60 s), run as written.
