# Paper p07 (ODUfinder) Sec. VI: new objects are learnt by adding their documents to the database
# "without the need to recompute the vocabulary tree" (a few new documents hardly change the word
# distribution; rebuild offline when many are added). Sec. VII-A's small database is 40 household
# objects enriched with 10 catalogue objects "to demonstrate incremental build-up". Here: a 51-product
# database (4 yaw views each, K = L = 5); 10 products spread over it are held back, the tree is trained
# on the other 41 and the 10 are then added to the unchanged tree (quantised, indexed, idf recomputed)
# vs the tree rebuilt on all 51; both recognise the same query renders (10 views of each added object
# and of 10 others). The claim is decided on the added objects' top-1 (the unknown flag aside).
id: p07_no_rebuild
title: "p07 Sec. VI: 10 objects added to the unchanged tree vs a rebuilt tree: accuracy and time"
task: p07_database
paper:
  citation: "D. Pangercic, V. Haltakov, M. Beetz: Fast and Robust Object Detection in Household Environments Using Vocabulary Trees with SIFT Descriptors (IROS 2011 workshop; title and authors not in the collection's text)"
  source: "Sec. VI, Sec. VII-A"
  published:
    - {quantity: "Sec. VI: added objects recognised without rebuilding the tree (no number printed)", unit: "fraction", metric: "top1_added/small/not_rebuilt"}
    - {quantity: "the same queries after a rebuild (no number printed)", unit: "fraction", metric: "top1_added/small/rebuilt"}
stand_in_note: >-
  The paper shows the incremental build-up only in a video and gives no accuracy or time for it. Ours:
  51 procedurally textured products (boxes, cans, bottles; datasets/textures) rendered by OSMesa at
  640 x 480 from 4 yaw views at 10 degrees elevation, framed at 90 % of the image height on black (as
  p07_table2's database), cv::SIFT (OpenCV defaults); the 10 added products are every fifth-or-so of the
  library (evenly spread over the three categories). Queries: each queried product alone from 10 yaw
  views (offset 25 degrees, 20 degrees elevation), framed at 60 % of the image height on mid-grey: 100
  queries of the added objects (95 % half-width <= 10 points) and 100 of 10 others (query_objects 20
  spread evenly, 10 of them among the added). The same queries, seeds and tree seed for both variants.
  Default (p07's share of the default suite): the database whole, 5 query views per object (50 queries
  of the added objects, 95 % half-width <= 15 points); the database is built once for both methods.
seed: 7
camera: {width: 640, height: 480}
databases:
  small:
    products: {categories: [box, can, bottle], instances_per_category: 17}
    views: {kind: yaw_ring, count: 4, elevation_deg: 10, radius_m: 0.6}
    frame_fill: 0.9
    background_grey: 0.0
    added_objects: 10
    query_objects: 20
    methods:
      - {name: p07_odufinder, label: not_rebuilt, adding: add_without_rebuild}
      - {name: p07_odufinder, label: rebuilt, adding: all_at_once}
queries: {views: {kind: yaw_ring, count: 10, elevation_deg: 20, yaw_offset_deg: 25, radius_m: 0.6}, frame_fill: 0.6, background_grey: 0.5}
quick:
  camera: {width: 320, height: 240}
  databases:
    small: {products: {instances_per_category: 3}, added_objects: 2, query_objects: 2}
  queries: {views: {count: 2}}
# default (README "Three sizes": p07's six default-suite files share 70 s (110 CPU-s)): the whole database
# (51 products x 4 views, the paper's 40 + 10 objects), 5 query views per queried object (halved from
# 10): 50 queries of the added objects and 50 of the others (the floor: 95 % Wilson half-width <= 15
# points at p = 0.5 needs >= 39). Measured (2026-12-25,
# a machine at load ~8 on 2 cores, a cold render cache): 27 CPU-s, 42 s wall.
default:
  queries: {views: {count: 5}}
