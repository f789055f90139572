# Paper p07 (ODUfinder) Table II: recognition of objects on a kitchen table from combined 2D-3D
# candidate detection ("Mode A", Sec. IV-A): plane + clusters of the 3D cloud projected into the
# camera image as ROIs, each ROI queried against the small (Semantic3D-like) database. Four scenes of
# 12 objects, 52 / 11 / 24 / 12 views; scene 1 holds one object the database does not know (the
# "green coffee box"), whose views fail when it gets a known label.
# Methods: ODUfinder with in-ROI over-segmentation (every cluster of >= 30 keypoints votes) and
# without it (the whole ROI is the one query document, fused the same way): the paper does not say
# which Table II used; the plain vocabulary tree (one document, best image) and brute-force SIFT
# with the ratio test (no unknown decision: a ROI without any match is "unknown") as baselines.
id: p07_table2
title: "p07 Table II: Mode A kitchen scenes, ROIs from plane + clusters, views failed per scene"
task: p07_retrieval
paper:
  citation: "D. Pangercic, V. Haltakov, M. Beetz: Fast and Robust Object Detection in Household Environments Using Vocabulary Trees with SIFT Descriptors (IROS 2011 workshop; title and authors not in the collection's text)"
  source: "Table II"
  published:
    - {quantity: "Table II scene 1: 52 views, 10 failures", value: 80.7, unit: "%", metric: "success_rate_pct/odufinder/scene_1", note: "truncated to one decimal as printed (42 / 52 = 80.77)",
      why: {kind: stand_in, text: "measured with cv::SIFT defaults (the method's extractor; the report's database_density table) at size default: the database images, framed like catalogue photos (database_frame_fill 0.9), hold 106 keypoints each (boxes 187, cans 86, bottles 45; 59 with every camera at 0.6 m), against the paper's ~382 (65,000 features / 170 images), so the stand-in database is ~3.6x too sparse, and the framing (59 -> 106) changed no success rate (ODUfinder's top-1 with the flag aside fell from 10 % to 5 % of the ROIs in Table II's layout): the binding limit is the query side. in the kitchen views (417 known-product ROIs, camera 0.4-1.8 m from the object, 1.2-1.6 m high) a ROI holds a median of 92 keypoints for boxes, 13 for cans, 17 for bottles, and 55 % of them fewer than 30 (the cluster minimum); product sizes are real-world (cans 26-50 mm radius, 70-160 mm high; bottles 18-32 cm; boxes 5-35 cm). Known at size default: every ROI of a known product is unknown: 31 of 41 ROIs hold no keypoint cluster of >= 30 (no vote at all), the other 10 score a best fused total below 0.5, and the whole-ROI and single-document variants score every ROI below 0.5 (ROI accuracy 0.15 = the unknown box flagged); with the flag aside the top-1 label is right for 5 % of the ROIs (whole-ROI document 15 %, brute-force SIFT 15 %, chance 8 %): at the robot-head range (1.2-1.6 m, Kinect v1 optics) a product spans ~40-100 px, so ROIs hold few keypoints and clusters of >= 30 are rare; the paper gives neither its distances nor its camera"}}
    - {quantity: "Table II scene 2: 11 views, 5 failures", value: 54.5, unit: "%", metric: "success_rate_pct/odufinder/scene_2",
      why: {kind: stand_in, text: "measured with cv::SIFT defaults (the method's extractor; the report's database_density table) at size default: the database images, framed like catalogue photos (database_frame_fill 0.9), hold 106 keypoints each (boxes 187, cans 86, bottles 45; 59 with every camera at 0.6 m), against the paper's ~382 (65,000 features / 170 images), so the stand-in database is ~3.6x too sparse, and the framing (59 -> 106) changed no success rate (ODUfinder's top-1 with the flag aside fell from 10 % to 5 % of the ROIs in Table II's layout): the binding limit is the query side. in the kitchen views (417 known-product ROIs, camera 0.4-1.8 m from the object, 1.2-1.6 m high) a ROI holds a median of 92 keypoints for boxes, 13 for cans, 17 for bottles, and 55 % of them fewer than 30 (the cluster minimum); product sizes are real-world (cans 26-50 mm radius, 70-160 mm high; bottles 18-32 cm; boxes 5-35 cm). Known at size default: every ROI of a known product is unknown: 31 of 41 ROIs hold no keypoint cluster of >= 30 (no vote at all), the other 10 score a best fused total below 0.5, and the whole-ROI and single-document variants score every ROI below 0.5 (ROI accuracy 0.15 = the unknown box flagged); with the flag aside the top-1 label is right for 5 % of the ROIs (whole-ROI document 15 %, brute-force SIFT 15 %, chance 8 %): at the robot-head range (1.2-1.6 m, Kinect v1 optics) a product spans ~40-100 px, so ROIs hold few keypoints and clusters of >= 30 are rare; the paper gives neither its distances nor its camera"}}
    - {quantity: "Table II scene 3: 24 views, 2 failures", value: 91.6, unit: "%", metric: "success_rate_pct/odufinder/scene_3",
      why: {kind: stand_in, text: "measured with cv::SIFT defaults (the method's extractor; the report's database_density table) at size default: the database images, framed like catalogue photos (database_frame_fill 0.9), hold 106 keypoints each (boxes 187, cans 86, bottles 45; 59 with every camera at 0.6 m), against the paper's ~382 (65,000 features / 170 images), so the stand-in database is ~3.6x too sparse, and the framing (59 -> 106) changed no success rate (ODUfinder's top-1 with the flag aside fell from 10 % to 5 % of the ROIs in Table II's layout): the binding limit is the query side. in the kitchen views (417 known-product ROIs, camera 0.4-1.8 m from the object, 1.2-1.6 m high) a ROI holds a median of 92 keypoints for boxes, 13 for cans, 17 for bottles, and 55 % of them fewer than 30 (the cluster minimum); product sizes are real-world (cans 26-50 mm radius, 70-160 mm high; bottles 18-32 cm; boxes 5-35 cm). Known at size default: every ROI of a known product is unknown: 31 of 41 ROIs hold no keypoint cluster of >= 30 (no vote at all), the other 10 score a best fused total below 0.5, and the whole-ROI and single-document variants score every ROI below 0.5 (ROI accuracy 0.15 = the unknown box flagged); with the flag aside the top-1 label is right for 5 % of the ROIs (whole-ROI document 15 %, brute-force SIFT 15 %, chance 8 %): at the robot-head range (1.2-1.6 m, Kinect v1 optics) a product spans ~40-100 px, so ROIs hold few keypoints and clusters of >= 30 are rare; the paper gives neither its distances nor its camera"}}
    - {quantity: "Table II scene 4: 12 views, 0 failures", value: 100, unit: "%", metric: "success_rate_pct/odufinder/scene_4",
      why: {kind: stand_in, text: "measured with cv::SIFT defaults (the method's extractor; the report's database_density table) at size default: the database images, framed like catalogue photos (database_frame_fill 0.9), hold 106 keypoints each (boxes 187, cans 86, bottles 45; 59 with every camera at 0.6 m), against the paper's ~382 (65,000 features / 170 images), so the stand-in database is ~3.6x too sparse, and the framing (59 -> 106) changed no success rate (ODUfinder's top-1 with the flag aside fell from 10 % to 5 % of the ROIs in Table II's layout): the binding limit is the query side. in the kitchen views (417 known-product ROIs, camera 0.4-1.8 m from the object, 1.2-1.6 m high) a ROI holds a median of 92 keypoints for boxes, 13 for cans, 17 for bottles, and 55 % of them fewer than 30 (the cluster minimum); product sizes are real-world (cans 26-50 mm radius, 70-160 mm high; bottles 18-32 cm; boxes 5-35 cm). Known at size default: every ROI of a known product is unknown: 31 of 41 ROIs hold no keypoint cluster of >= 30 (no vote at all), the other 10 score a best fused total below 0.5, and the whole-ROI and single-document variants score every ROI below 0.5 (ROI accuracy 0.15 = the unknown box flagged); with the flag aside the top-1 label is right for 5 % of the ROIs (whole-ROI document 15 %, brute-force SIFT 15 %, chance 8 %): at the robot-head range (1.2-1.6 m, Kinect v1 optics) a product spans ~40-100 px, so ROIs hold few keypoints and clusters of >= 30 are rare; the paper gives neither its distances nor its camera"}}
    - {quantity: "Table II total: 99 views, 17 failures", value: 82.8, unit: "%", metric: "success_rate_pct/odufinder/total",
      why: {kind: stand_in, text: "measured with cv::SIFT defaults (the method's extractor; the report's database_density table) at size default: the database images, framed like catalogue photos (database_frame_fill 0.9), hold 106 keypoints each (boxes 187, cans 86, bottles 45; 59 with every camera at 0.6 m), against the paper's ~382 (65,000 features / 170 images), so the stand-in database is ~3.6x too sparse, and the framing (59 -> 106) changed no success rate (ODUfinder's top-1 with the flag aside fell from 10 % to 5 % of the ROIs in Table II's layout): the binding limit is the query side. in the kitchen views (417 known-product ROIs, camera 0.4-1.8 m from the object, 1.2-1.6 m high) a ROI holds a median of 92 keypoints for boxes, 13 for cans, 17 for bottles, and 55 % of them fewer than 30 (the cluster minimum); product sizes are real-world (cans 26-50 mm radius, 70-160 mm high; bottles 18-32 cm; boxes 5-35 cm). Known at size default: every ROI of a known product is unknown: 31 of 41 ROIs hold no keypoint cluster of >= 30 (no vote at all), the other 10 score a best fused total below 0.5, and the whole-ROI and single-document variants score every ROI below 0.5 (ROI accuracy 0.15 = the unknown box flagged); with the flag aside the top-1 label is right for 5 % of the ROIs (whole-ROI document 15 %, brute-force SIFT 15 %, chance 8 %): at the robot-head range (1.2-1.6 m, Kinect v1 optics) a product spans ~40-100 px, so ROIs hold few keypoints and clusters of >= 30 are rare; the paper gives neither its distances nor its camera"}}
    - {quantity: "Table I: Semantic3D features per database image (65,000 / 170)", value: 382.4, unit: "keypoints", metric: "database_keypoints_per_image", note: "libsiftfast in the paper, cv::SIFT defaults here",
      why: {kind: stand_in, text: "procedural label artwork: framed like catalogue photos (90 % of the image height), the stand-in's database images hold 106 keypoints (boxes 187, cans 86, bottles 45); with every camera at 0.6 m instead, 59"}}
stand_in_note: >-
  The paper's database (Semantic3D: 40 household objects and 10 web-shop products, 170 images, 3-4
  views each) and its four kitchen scenes (PR2, Kinect and camera, 99 views along the robot's path)
  become procedurally textured products (datasets/textures: boxes, cans, bottles with seeded label
  artwork) rendered with OSMesa: the database from 4 yaw views at 10 degrees elevation, each framed
  so the object's bounding sphere spans 90 % of the 640x480 image's height, the scenes as table-top arrangements (upright, seeded per scene) seen from robot-head
  cameras at random azimuths (1.2-1.6 m high, 30-60 degrees down), with the Kinect v1 noise model on
  the depth. Mode A's parameters are not in the paper (its ref. [8]): p01's table-top segmentation
  (1 cm plane, 2 cm clusters, >= 150 points); a ROI is the bounding box of a cluster's pixels padded by
  8 px. A cluster's truth is the object under most of its pixels (clusters of the table are dropped).
  A view fails when any ROI gets a wrong answer or no object was segmented. Full size: 51 products
  (204 database images, near the paper's 170) and the paper's 52 / 11 / 24 / 12 views; default (a
  protocol difference, criterion "<= 60 s on 2 cores"): 12 products (48 images) and 6 / 3 / 4 / 3 views.
seed: 7
dataset: {kind: product_textures, categories: [box, can, bottle], instances_per_category: 17}
unknown_objects: {categories: [box], instances_per_category: 1, seed: 1001}
database_views: {kind: yaw_ring, count: 4, elevation_deg: 10, radius_m: 0.6}
# Database images are product photos (Semantic3D, web-shop catalogues): each object's cameras move along
# their rays until its bounding sphere spans 90 % of the image height (a framing choice made before any run).
database_frame_fill: 0.9
camera: {width: 640, height: 480}
scenes:
  - {name: scene_1, objects: [box_00, can_00, bottle_00, unknown_box_00], cameras: 52}
  - {name: scene_2, objects: [box_01, can_01, bottle_01], cameras: 11}
  - {name: scene_3, objects: [box_02, can_02, bottle_02], cameras: 24}
  - {name: scene_4, objects: [box_03, can_03, bottle_03], cameras: 12}
methods:
  - name: p07_odufinder
    label: odufinder
  - name: p07_odufinder
    label: odufinder_whole_roi
    params: {cluster_queries: false, include_full_doc: true}
  - name: p07_odufinder
    label: vocabulary_tree_single
    params: {scoring: single_document}
  - name: opencv_bf_ratio
    label: sift_bf_ratio
    params: {detector: {features: sift}, ratio: 0.8}
quick:
  dataset: {categories: [box, can], instances_per_category: 2}
  camera: {width: 320, height: 240}
  scenes:
    - {name: scene_1, objects: [box_00, can_00, unknown_box_00], cameras: 1}
    - {name: scene_2, objects: [box_01, can_01], cameras: 1}
    - {name: scene_3, objects: [box_00, can_01], cameras: 1}
    - {name: scene_4, objects: [box_01, can_00], cameras: 1}
default:
  dataset: {instances_per_category: 4}
  scenes:
    - {name: scene_1, objects: [box_00, can_00, bottle_00, unknown_box_00], cameras: 6}
    - {name: scene_2, objects: [box_01, can_01, bottle_01], cameras: 3}
    - {name: scene_3, objects: [box_02, can_02, bottle_02], cameras: 4}
    - {name: scene_4, objects: [box_03, can_03, bottle_03], cameras: 3}
