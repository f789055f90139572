# Paper p07 (ODUfinder) Table I: the two databases' images, features, training time and cluster query
# time. The Germandeli catalogue (3500 web-shop photos, 2.5 M SIFT features, tree K = L = 6) becomes
# 3501 procedurally textured products (boxes, cans, bottles), each rendered once, frontally, framed like
# a web-shop photo on white; the Semantic3D database (40 household objects + 10 catalogue items, 170
# images, K = L = 5) becomes 42 products x 4 yaw views = 168 images. Training = the tree's hierarchical
# k-means + quantising the images into documents + idf (timed apart); cv::SIFT over the images is
# timed on its own. Query time per query image (a product rendered alone from another view, on
# mid-grey): SIFT, keypoint clustering (Eq. 1 radius, reference core rule), quantisation and find of
# every cluster of >= 30 keypoints; "cluster query" = clustering + quantise + find. Each trial runs on
# one thread (OpenCV on the calling thread): the issue's one-core speed goals are beside the times.
id: p07_table1
title: "p07 Table I: database images, features, training time and cluster query time"
task: p07_database
paper:
  citation: "D. Pangercic, V. Haltakov, M. Beetz: Fast and Robust Object Detection in Household Environments Using Vocabulary Trees with SIFT Descriptors (IROS 2011 workshop; title and authors not in the collection's text)"
  source: "Table I, Sec. VII-A"
  published:
    - {quantity: "Table I Germandeli: nr. images", value: 3500, unit: "images", metric: "images/catalogue/odufinder",
       why: {kind: protocol, text: "size default renders a 60-product catalogue (Table I's quantities are counts and times, cut by time: README Three sizes); full renders 3501 (three categories of 1167)"}}
    - {quantity: "Table I Germandeli: nr. features", value: 2500000, unit: "keypoints", metric: "features/catalogue/odufinder",
       why: {kind: stand_in, text: "measured at size default: 121 cv::SIFT keypoints per rendered catalogue photo (7,252 over 60) vs the paper's ~714 per web-shop photo: procedural label artwork, rendered once, carries ~6x fewer keypoints; and the default catalogue holds 60 images, not 3500"}}
    - {quantity: "Table I Germandeli: training time", value: 3600, unit: "s", metric: "train_with_sift_s/catalogue/odufinder", note: "1 h as printed; ours: SIFT + k-means + index, on one core",
       why: {kind: stand_in, text: "measured at size default on a shared machine (load ~10 on 2 cores): 28.1 s of SIFT (468 ms a 640 x 480 image under that load) + 0.22 s of k-means and index for 60 images and 7,252 features, not the paper's 3500 images and 2.5 M features on 2011 PR2 computers; p07_odufinder_bench times the 2.5 M-row build alone (55 s)"}}
    - {quantity: "Table I Germandeli: cluster query time", value: 90, unit: "ms", metric: "cluster_query_ms/catalogue/odufinder", note: "the paper does not say what it covers; ours: clustering + quantise + find of one query image's clusters (with SIFT: query_with_sift_ms)",
       why: {kind: stand_in, text: "measured at size default: 0.58 ms a query image against 60 documents (with SIFT 342 ms on a shared machine at load ~10); the paper's 90 ms is for 3500 documents and real shelf images of ~700+ keypoints on 2011 hardware, and it does not say whether SIFT is in it"}}
    - {quantity: "Table I Semantic3D: nr. images", value: 170, unit: "images", metric: "images/small/odufinder",
       why: {kind: protocol, text: "42 products x 4 yaw views (three categories of 14), the nearest the product grid gets to 170"}}
    - {quantity: "Table I Semantic3D: nr. features", value: 65000, unit: "keypoints", metric: "features/small/odufinder",
       why: {kind: stand_in, text: "measured: 100 cv::SIFT keypoints per rendered database image (16,807 over 168) vs the paper's ~382 (65,000 / 170): procedural label artwork, as p07_table2's database_density"}}
    - {quantity: "Table I Semantic3D: training time", value: 60, unit: "s", metric: "train_with_sift_s/small/odufinder", note: "1 min as printed",
       why: {kind: stand_in, text: "measured on a shared machine (other jobs building): 21.2 s of SIFT (126 ms an image under that load) + 0.20 s of k-means and index; p07_odufinder_bench on one core of the idle machine: 15.9 s for 170 artwork images"}}
    - {quantity: "Table I Semantic3D: cluster query time", value: 50, unit: "ms", metric: "cluster_query_ms/small/odufinder",
       why: {kind: stand_in, text: "measured: 0.07 ms a query image against 168 documents (with SIFT 143 ms on a shared machine); the paper's 50 ms on 2011 hardware, SIFT in it or not unsaid"}}
stand_in_note: >-
  The paper's catalogue is 3500 Germandeli web-shop photos (about 714 libsiftfast features each) and its
  small database 170 photos of 50 objects (about 382 each), trained on the PR2's 2011 computers. Ours are
  procedurally textured products (datasets/textures: boxes, cans and bottles with seeded label artwork)
  rendered by OSMesa at 640 x 480 with the Kinect v1 field of view, each framed so its bounding sphere
  spans 90 % of the image height (the catalogue: one frontal view on white; the small database: 4 yaw
  views at 10 degrees elevation on black, as p07_table2's database), cv::SIFT (OpenCV defaults) in place
  of libsiftfast, timed on this 2-core machine (each trial on one thread; other jobs may share it: see
  the provenance). Queries: the product alone from other views (yaw +25 degrees, 20 degrees elevation),
  framed at 60 % of the image height on mid-grey. Full size: the paper's 3500 (3501) and 170 (168)
  images; default (p07's share of the default suite, a protocol difference): a 60-image catalogue
  with 40 queries and the full small database.
seed: 7
camera: {width: 640, height: 480}
databases:
  catalogue:
    products: {categories: [box, can, bottle], instances_per_category: 1167}
    views: {kind: yaw_ring, count: 1, elevation_deg: 0, radius_m: 0.6}
    frame_fill: 0.9
    background_grey: 1.0
    query_objects: 300
    methods:
      - {name: p07_odufinder, label: odufinder, params: {tree: {branching: 6, depth: 6}}}
  small:
    products: {categories: [box, can, bottle], instances_per_category: 14}
    views: {kind: yaw_ring, count: 4, elevation_deg: 10, radius_m: 0.6}
    frame_fill: 0.9
    background_grey: 0.0
    query_objects: 0
    methods:
      - {name: p07_odufinder, label: odufinder, params: {tree: {branching: 5, depth: 5}}}
queries: {views: {kind: yaw_ring, count: 1, elevation_deg: 20, yaw_offset_deg: 25, radius_m: 0.6}, frame_fill: 0.6, background_grey: 0.5}
speed_goals:
  - {quantity: "catalogue build without SIFT (k-means + index; goal set for 2.5 M features)", metric: "train_s/catalogue/odufinder", at_most: 180, unit: "s"}
  - {quantity: "catalogue build with SIFT (goal set for 3500 images)", metric: "train_with_sift_s/catalogue/odufinder", at_most: 600, unit: "s"}
  - {quantity: "small database build with SIFT (170 images)", metric: "train_with_sift_s/small/odufinder", at_most: 15, unit: "s"}
  - {quantity: "cluster query (clustering + quantise + find) against the catalogue", metric: "cluster_query_ms/catalogue/odufinder", at_most: 5, unit: "ms"}
  - {quantity: "a query image with SIFT against the small database", metric: "query_with_sift_ms/small/odufinder", at_most: 50, unit: "ms"}
quick:
  camera: {width: 320, height: 240}
  databases:
    catalogue: {products: {instances_per_category: 4}, query_objects: 4}
    small: {products: {instances_per_category: 2}, views: {count: 2}}
# default (README "Three sizes": p07's six default-suite files share 70 s (110 CPU-s)): Table I's quantities
# are counts and times, not proportions, so the catalogue is cut by time: 60 products (halved from 120)
# and 40 query images (the catalogue top-1 / top-5, not in the paper, rest on them: 95 % half-width
# <= 15 points). What this changes: the catalogue's nr. images, nr. features and training time are
# for 60 images, not 3500 (their per-image rates are comparable), and its cluster query time searches
# 60 documents. The small database runs whole. Measured
# (2026-12-25, a machine at load ~10 on 2 cores): 19 CPU-s, 72 s wall.
default:
  databases:
    catalogue: {products: {instances_per_category: 20}, query_objects: 40}
