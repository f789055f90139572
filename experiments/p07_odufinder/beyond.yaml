# Paper p07 (ODUfinder), beyond the paper (issue 22, beyond.yaml; Mode B, the shelf of Fig. 7): how well the
# keypoint over-segmentation (Sec. V-C, Eq. 1) cuts a shelf image into its products, and how recognition falls
# with the target's visible share. The paper shows neither; both test the premise of its fusion claim (clusters
# are object-like regions, so their votes add up on the right products).
#  - Cluster purity against the true masks, per condition and method: purity = keypoints of a queried cluster
#    (>= s_cluster) on its majority product / its keypoints, pooled over the views; merged = clusters in which a
#    second product holds >= 20 % of the keypoints; covered = products in view that are the majority of a
#    cluster of purity >= 0.8 (experiments/families/p07_odufinder/p07_shelf.h).
#  - Instance top-1 against the target's visible share (its mask pixels behind the board / alone), every
#    condition's views binned.
# The third study the issue names, ROI IoU against the Kinect-to-camera extrinsic error, is Mode A's
# (p07_beyond_extrinsics, another family).
id: p07_beyond
title: "p07 beyond the paper: over-segmentation purity against the true masks, top-1 vs the target's visible share"
task: p07_shelf
suite: nightly
paper:
  citation: "D. Pangercic, V. Haltakov, M. Beetz: Fast and Robust Object Detection in Household Environments Using Vocabulary Trees with SIFT Descriptors (IROS 2011 workshop; title and authors not in the collection's text)"
  source: "Sec. V-C (Eq. 1, the over-segmentation; the fusion claim's premise); no table or figure of these quantities"
stand_in_note: >-
  As p07_fig7: the catalogue of procedurally textured boxes, cans and bottles (one frontal photo each on
  white, framed at 90 % of the image height), shelf views of a target with 2 or 4 catalogue neighbours or
  behind a plain board covering 20-80 % of its width, from 0.4-0.5 m, +-30 degrees of yaw, 0-15 of
  elevation, Lambert shading. The true masks are the renderer's instance ids.
seed: 7
camera: {width: 640, height: 480}
catalogue:
  products: {categories: [box, can, bottle], instances_per_category: 1167}
  views: {kind: yaw_ring, count: 1, elevation_deg: 0, radius_m: 0.6}
  frame_fill: 0.9
  background_grey: 1.0
# ODUfinder as in p07_fig7 (Eq. 1's radius, the reference growing rule, s_cluster 30), Eq. 1 replaced by fixed
# radii at the ends of its range (14 and 25 px), the paper's connected components; the plain vocabulary tree
# (no clusters) for the visible-share curve.
methods:
  - {name: p07_odufinder, label: odufinder, params: {tree: {branching: 6, depth: 6}}}
  - {name: p07_odufinder, label: fixed_radius_14px, params: {segmentation: {fixed_radius_px: 14}, tree: {branching: 6, depth: 6}}}
  - {name: p07_odufinder, label: fixed_radius_25px, params: {segmentation: {fixed_radius_px: 25}, tree: {branching: 6, depth: 6}}}
  - {name: p07_odufinder, label: components_rule, params: {segmentation: {core_rule: components}, tree: {branching: 6, depth: 6}}}
  - {name: p07_odufinder, label: vocabulary_tree_single, params: {scoring: single_document, tree: {branching: 6, depth: 6}}}
# The camera distance as p07_fig7's (chosen there by the target's keypoint count).
shelf: {targets: 300, distance_min_m: 0.4, distance_max_m: 0.5, yaw_max_deg: 30, elevation_max_deg: 15, gap_m: 0.01, background_grey: 0.5}
conditions:
  - {name: alone, neighbours: 0, occlusion: 0}
  - {name: three_products, neighbours: 2, occlusion: 0}
  - {name: five_products, neighbours: 4, occlusion: 0}
  - {name: occluded_20, neighbours: 0, occlusion: 0.2}
  - {name: occluded_40, neighbours: 0, occlusion: 0.4}
  - {name: occluded_60, neighbours: 0, occlusion: 0.6}
  - {name: occluded_80, neighbours: 0, occlusion: 0.8}
cluster_purity: true
visible_fraction_bins: [[0.0, 0.2], [0.2, 0.4], [0.4, 0.6], [0.6, 0.8], [0.8, 1.0]]
tolerances: {}
timing_noise_ratio: 1.5
# CI smoke test: seconds; 9 products, 3 targets at 320 x 240.
quick:
  camera: {width: 320, height: 240}
  catalogue: {products: {instances_per_category: 3}}
  shelf: {targets: 3}
# default (nightly, <= 60 s a file): as p07_fig7's default, 150 products and 48 targets (95 % Wilson half-width
# <= 15 points per condition at p = 0.5), every condition and method.
default:
  catalogue: {products: {instances_per_category: 50}}
  shelf: {targets: 48}
