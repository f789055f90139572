# Paper p07 (ODUfinder) Fig. 7 and Sec. V-C: products photographed on supermarket shelves, recognised
# against the Germandeli catalogue with over-segmentation. The paper's figure is qualitative (one
# wrong first match of 12 shown, attributed to low resolution; a juice whose flavour is not first but
# in the top 5). Its central claim (Sec. V-C): summing the votes of the keypoint clusters beats the
# original single-document retrieval when several database objects share the region, and under
# partial occlusion. Here: every target product of the catalogue stands on a rendered shelf, alone,
# with 2 or 4 catalogue neighbours, or behind a board covering 20 / 40 / 60 % of its width; the whole
# 640 x 480 image is the region. Methods: ODUfinder (clusters of >= 30 keypoints, top-10 votes, the
# reference growing rule), with the whole image as one more vote (early reference code), and the
# plain vocabulary tree (one document: the baseline); ablations of the radius law, the growing rule,
# s_cluster and the idf switch in the full size.
id: p07_fig7
title: "p07 Fig. 7: shelf views against the catalogue, fusion vs single-document retrieval, neighbours and occlusion"
task: p07_shelf
paper:
  citation: "D. Pangercic, V. Haltakov, M. Beetz: Fast and Robust Object Detection in Household Environments Using Vocabulary Trees with SIFT Descriptors (IROS 2011 workshop; title and authors not in the collection's text)"
  source: "Fig. 7, Sec. V-C, Sec. VII-B"
  published:
    - {quantity: "Fig. 7 rows 1-3: first match right in 11 of the 12 views shown (a figure, not a test set)", value: 0.9167, unit: "fraction", metric: "top1/alone/odufinder",
       why: {kind: stand_in, text: "measured at size default: a target alone on our shelf carries 91 cv::SIFT keypoints at 0.4-0.5 m (its rendered artwork holds 116-119 per catalogue photo), so few keypoint clusters reach s_cluster = 30 and ODUfinder finds 45.8 % of the 48 targets alone, the plain tree 75.0 %, the tree with the whole-image vote 77.1 %; the paper's shelf photos are real packaging at hand-held range, and its figure shows 12 views, not a test set"}}
stand_in_note: >-
  The paper's test images are hand-held photos in a German grocery store against 3500 Germandeli
  web-shop photos. Ours: the catalogue as p07_table1's (procedurally textured boxes, cans and bottles,
  one frontal photo each on white, framed at 90 % of the 640 x 480 image height); a shelf view is the
  target with its neighbours (other catalogue products, 1 cm apart, bottoms aligned, fronts towards
  the catalogue camera) or behind a plain board covering 20-60 % of its width, on mid-grey, seen from
  0.4-0.5 m (the distance criterion is beside shelf:), +-30 degrees of yaw and 0-15 degrees of
  elevation (seeded per target); Lambert shading, no highlights, blur or noise. Measured at size
  default: 91 SIFT keypoints on the target alone, 89 with 4 neighbours, 65 with 40 % of it covered.
  Full size: 3501 products, 300 targets, six conditions; default (p07's share of the default suite,
  a protocol difference): 150 products, 48 targets (the floor: 95 % half-width <= 15 points) and three
  conditions (alone, five_products, occluded_40).
seed: 7
camera: {width: 640, height: 480}
catalogue:
  products: {categories: [box, can, bottle], instances_per_category: 1167}
  views: {kind: yaw_ring, count: 1, elevation_deg: 0, radius_m: 0.6}
  frame_fill: 0.9
  background_grey: 1.0
methods:
  - {name: p07_odufinder, label: odufinder, params: {tree: {branching: 6, depth: 6}}}
  - {name: p07_odufinder, label: odufinder_whole_image_vote, params: {include_full_doc: true, tree: {branching: 6, depth: 6}}}
  - {name: p07_odufinder, label: vocabulary_tree_single, params: {scoring: single_document, tree: {branching: 6, depth: 6}}}
  # Ablations (issue 22): a fixed growing radius instead of Eq. 1, Eq. 1's extremes read as radii, the
  # paper's connected components instead of the reference code's core rule, the paper's lower
  # s_cluster, idf on the database vectors too (the reference code leaves them at 1).
  - {name: p07_odufinder, label: fixed_radius_14px, params: {segmentation: {fixed_radius_px: 14}, tree: {branching: 6, depth: 6}}}
  - {name: p07_odufinder, label: fixed_radius_20px, params: {segmentation: {fixed_radius_px: 20}, tree: {branching: 6, depth: 6}}}
  - {name: p07_odufinder, label: fixed_radius_25px, params: {segmentation: {fixed_radius_px: 25}, tree: {branching: 6, depth: 6}}}
  - {name: p07_odufinder, label: linear_radii, params: {segmentation: {units: linear}, tree: {branching: 6, depth: 6}}}
  - {name: p07_odufinder, label: components_rule, params: {segmentation: {core_rule: components}, tree: {branching: 6, depth: 6}}}
  - {name: p07_odufinder, label: s_cluster_20, params: {s_cluster: 20, tree: {branching: 6, depth: 6}}}
  - {name: p07_odufinder, label: idf_on_database_vectors, params: {tree: {branching: 6, depth: 6, idf_on_db_vectors: true}}}
  # The paper's SIFT: libsiftfast (Debian's libotbsiftfast-8.1-1) instead of cv::SIFT, everything else as
  # `odufinder` (its own catalogue features and tree); Eq. 1's A = 800 was set for libsiftfast's counts.
  - {name: p07_odufinder, label: libsiftfast, params: {detector: {features: libsiftfast}, tree: {branching: 6, depth: 6}}}
# Camera distance 0.4-0.5 m, chosen by the target's keypoint count (not by any recognition result):
# distance_min_m = 0.4, the issue's nearest hand-held distance, where the tallest catalogue product
# (a 0.35 m box) still fits the image height (0.36 m at 0.4 m); distance_max_m = 0.5, the farthest
# probed distance at which three quarters of the targets alone carry >= s_cluster = 30 SIFT
# keypoints, so that a cluster of s_cluster can form. Probe (2026-12-25, 96 catalogue products as
# targets, alone, at a fixed distance): lower quartile / median of the target's keypoints 55 / 76 at
# 0.3 m, 42 / 58 at 0.4 m, 30 / 42 at 0.5 m, 21 / 30 at 0.7 m. A median >= 100 (the margin wanted for
# s_cluster = 30) is reached at no distance from 0.3 m: the procedural artwork carries 119 keypoints
# in a whole catalogue photo.
shelf: {targets: 300, distance_min_m: 0.4, distance_max_m: 0.5, yaw_max_deg: 30, elevation_max_deg: 15, gap_m: 0.01, background_grey: 0.5}
conditions:
  - {name: alone, neighbours: 0, occlusion: 0}
  - {name: three_products, neighbours: 2, occlusion: 0}
  - {name: five_products, neighbours: 4, occlusion: 0}
  - {name: occluded_20, neighbours: 0, occlusion: 0.2}
  - {name: occluded_40, neighbours: 0, occlusion: 0.4}
  - {name: occluded_60, neighbours: 0, occlusion: 0.6}
compare: {fused: odufinder, single: vocabulary_tree_single}
quick:
  camera: {width: 320, height: 240}
  catalogue: {products: {instances_per_category: 3}}
  shelf: {targets: 3}
# default (README "Three sizes": p07's six default-suite files share 70 s (110 CPU-s)): 150 products, 48
# targets (the floor: 95 % Wilson half-width <= 15 points at p = 0.5 needs >= 39; halved from 96) and
# three of the six conditions: the target alone (the reference), with 4 neighbours (the larger
# neighbour count) and 40 % occluded (the middle of the occlusion sweep); every method. The full size
# runs all six conditions. Measured
# (2026-12-25, a machine at load ~14 on 2 cores): 22 CPU-s, 162 s wall.
default:
  catalogue: {products: {instances_per_category: 50}}
  shelf: {targets: 48}
  conditions:
    - {name: alone, neighbours: 0, occlusion: 0}
    - {name: five_products, neighbours: 4, occlusion: 0}
    - {name: occluded_40, neighbours: 0, occlusion: 0.4}
