# Paper p07 (ODUfinder) Fig. 7, row 4 and Sec. VII-B: a strawberry juice whose best match is another
# flavour of the same make; "the first 6 matches are juices of the same make with very similar
# packaging, which differ only in respect to the small text in the middle of the package and in the
# flavor drawing on the bottom ... the correct flavor is not always first place, but in the top 5".
# Here the whole catalogue is in families of 6 flavours (the paper's "first 6 matches"): the members of
# a family share the shape and artwork and differ in a panel in the lower middle of every artwork
# (a third of its width, a fifth of its height: a word and a drawing; datasets/textures
# flavours_per_family). Shelf views as p07_fig7 (the target alone and with 2 neighbours); instance
# top-1 / 5 / 10 and family top-1.
id: p07_fig7_flavours
title: "p07 Fig. 7 row 4: product families of 6 flavours, family vs instance top-1, flavour in the top 5"
task: p07_shelf
paper:
  citation: "D. Pangercic, V. Haltakov, M. Beetz: Fast and Robust Object Detection in Household Environments Using Vocabulary Trees with SIFT Descriptors (IROS 2011 workshop; title and authors not in the collection's text)"
  source: "Fig. 7 row 4, Sec. VII-B"
  published:
    - {quantity: "Fig. 7 row 4: the family right at top-1 (no number printed)", unit: "fraction", metric: "family_top1/alone/odufinder"}
    - {quantity: "Fig. 7 row 4: the flavour within the top 5 (no number printed)", unit: "fraction", metric: "top5/alone/odufinder"}
stand_in_note: >-
  The paper's juices are real packages of one make photographed on a shelf against the Germandeli
  catalogue. Ours: p07_fig7's shelf (procedurally textured boxes, cans and bottles, one frontal
  catalogue photo each on white; shelf views on mid-grey at 0.4-0.5 m, +-30 degrees of yaw, 0-15
  degrees of elevation; Lambert shading, no highlights, blur or noise) with the whole catalogue in
  families of 6 flavours that share the shape and artwork and differ in a panel of a third of the
  width and a fifth of the height (a word and a drawing). Full size: 3501 products (583 families and
  a partial one), 300 targets; default (p07's share of the default suite, a protocol difference): 144
  products (24 families), 48 targets (the floor: 95 % half-width <= 15 points).
seed: 7
camera: {width: 640, height: 480}
catalogue:
  products: {categories: [box, can, bottle], instances_per_category: 1167, flavours_per_family: 6}
  views: {kind: yaw_ring, count: 1, elevation_deg: 0, radius_m: 0.6}
  frame_fill: 0.9
  background_grey: 1.0
methods:
  - {name: p07_odufinder, label: odufinder, params: {tree: {branching: 6, depth: 6}}}
  - {name: p07_odufinder, label: vocabulary_tree_single, params: {scoring: single_document, tree: {branching: 6, depth: 6}}}
# Camera distance 0.4-0.5 m by p07_fig7's keypoint-count criterion (its comment beside shelf:).
shelf: {targets: 300, distance_min_m: 0.4, distance_max_m: 0.5, yaw_max_deg: 30, elevation_max_deg: 15, gap_m: 0.01, background_grey: 0.5}
conditions:
  - {name: alone, neighbours: 0, occlusion: 0}
  - {name: three_products, neighbours: 2, occlusion: 0}
compare: {fused: odufinder, single: vocabulary_tree_single, family: alone}
quick:
  camera: {width: 320, height: 240}
  catalogue: {products: {instances_per_category: 6}}
  shelf: {targets: 3}
# default (README "Three sizes": p07's six default-suite files share 70 s (110 CPU-s)): 144 products (8
# families of 6 per category) and 48 targets (the floor: 95 % Wilson half-width <= 15 points at
# p = 0.5 needs >= 39; halved from 96); both conditions and methods. Measured
# (2026-12-25, a machine at load ~14 on 2 cores): 19 CPU-s, 158 s wall.
default:
  catalogue: {products: {instances_per_category: 48}}
  shelf: {targets: 48}
