# Paper p07 (ODUfinder) Table III and Sec. VII-C: the unknown object of scene 1 (the "green coffee
# box") is flagged unknown (best fused score below 0.5), then learnt and scene 1 is run again. Rows
# of `odufinder` give the unknown flag's precision and recall (Table III (a)). Two learned copies of
# the method follow, each with the tree unchanged:
#  - `odufinder_learned_flagged` learnt the paper's way: the ROI crops of the unknown object in the
#    very test views the plain method flagged unknown become its documents, and those views are then
#    re-tested (test-set contamination: the score measures recall of learnt images, not recognition);
#  - `odufinder_learned` learnt the clean way (issue 22 (b)): in-hand renders of the object alone,
#    upright, every 30 degrees of yaw (Sec. VI's in-hand loop); no test image is learnt.
id: p07_table3
title: "p07 Table III: scene 1 before and after learning the unknown object (from the flagged test views as the paper, and from in-hand renders; tree unchanged)"
task: p07_retrieval
paper:
  citation: "D. Pangercic, V. Haltakov, M. Beetz: Fast and Robust Object Detection in Household Environments Using Vocabulary Trees with SIFT Descriptors (IROS 2011 workshop; title and authors not in the collection's text)"
  source: "Table III, Table II (scene 1), Sec. VII-C"
  published:
    - {quantity: "Table II scene 1 before learning: 52 views, 10 failures", value: 80.7, unit: "%", metric: "success_rate_pct/odufinder/scene_1",
      why: {kind: stand_in, text: "measured with cv::SIFT defaults (the method's extractor; the report's database_density table) at size default: the database images, framed like catalogue photos (database_frame_fill 0.9), hold 106 keypoints each (boxes 187, cans 86, bottles 45; 59 with every camera at 0.6 m), against the paper's ~382 (65,000 features / 170 images), so the stand-in database is ~3.6x too sparse, and the framing (59 -> 106) changed no success rate (ODUfinder's top-1 with the flag aside fell from 10 % to 5 % of the ROIs in Table II's layout): the binding limit is the query side. in the kitchen views (417 known-product ROIs, camera 0.4-1.8 m from the object, 1.2-1.6 m high) a ROI holds a median of 92 keypoints for boxes, 13 for cans, 17 for bottles, and 55 % of them fewer than 30 (the cluster minimum); product sizes are real-world (cans 26-50 mm radius, 70-160 mm high; bottles 18-32 cm; boxes 5-35 cm). Known at size default: as p07_table2, every ROI of a known product is flagged unknown, so every view fails before learning"}}
    - {quantity: "Table III scene 1 after learning from the flagged views (the paper's protocol): 52 views, 2 failures", value: 96.0, unit: "%", metric: "success_rate_pct/odufinder_learned_flagged/scene_1", note: "50 / 52 = 96.15; the paper prints 96.0",
      why: {kind: stand_in, text: "measured with cv::SIFT defaults (the method's extractor; the report's database_density table) at size default: the database images, framed like catalogue photos (database_frame_fill 0.9), hold 106 keypoints each (boxes 187, cans 86, bottles 45; 59 with every camera at 0.6 m), against the paper's ~382 (65,000 features / 170 images), so the stand-in database is ~3.6x too sparse, and the framing (59 -> 106) changed no success rate (ODUfinder's top-1 with the flag aside fell from 10 % to 5 % of the ROIs in Table II's layout): the binding limit is the query side. in the kitchen views (417 known-product ROIs, camera 0.4-1.8 m from the object, 1.2-1.6 m high) a ROI holds a median of 92 keypoints for boxes, 13 for cans, 17 for bottles, and 55 % of them fewer than 30 (the cluster minimum); product sizes are real-world (cans 26-50 mm radius, 70-160 mm high; bottles 18-32 cm; boxes 5-35 cm). Known at size default: the 3 ROIs of the unknown box were flagged and learnt as documents, and re-tested they are still unknown: a learnt crop is found only through a cluster of >= 30 keypoints, and these crops hold none (their outcomes show no top-1 label at all); every known product stays unknown too (p07_table2), so learning cannot help while no ROI passes"}}
    - {quantity: "Table III scene 1 after learning, next to our clean variant (in-hand renders; the paper learnt the flagged test views): 52 views, 2 failures", value: 96.0, unit: "%", metric: "success_rate_pct/odufinder_learned/scene_1", note: "50 / 52 = 96.15; the paper prints 96.0",
      why: {kind: protocol, text: "the paper learnt the very views it re-tested; this row learns 12 in-hand renders of the object alone instead, so it measures recognition of a learnt object in unseen views. Besides, measured with cv::SIFT defaults (the method's extractor; the report's database_density table) at size default: the database images, framed like catalogue photos (database_frame_fill 0.9), hold 106 keypoints each (boxes 187, cans 86, bottles 45; 59 with every camera at 0.6 m), against the paper's ~382 (65,000 features / 170 images), so the stand-in database is ~3.6x too sparse, and the framing (59 -> 106) changed no success rate (ODUfinder's top-1 with the flag aside fell from 10 % to 5 % of the ROIs in Table II's layout): the binding limit is the query side. in the kitchen views (417 known-product ROIs, camera 0.4-1.8 m from the object, 1.2-1.6 m high) a ROI holds a median of 92 keypoints for boxes, 13 for cans, 17 for bottles, and 55 % of them fewer than 30 (the cluster minimum); product sizes are real-world (cans 26-50 mm radius, 70-160 mm high; bottles 18-32 cm; boxes 5-35 cm). Known at size default: after learning the unknown box is still unknown (its 3 ROIs), and every known product too (p07_table2: most ROIs hold no cluster of >= 30 keypoints, the rest score below 0.5); learning cannot help while no ROI passes"}}
stand_in_note: >-
  Scene 1 of p07_table2 (p07_table2's stand-in note describes the data), with its unknown object
  learnt as documents without rebuilding the tree, once from the ROI crops the plain method flagged
  unknown in the test views (the paper's protocol) and once from 12 in-hand renders (yaw steps of 30
  degrees at 10 degrees elevation and 0.6 m; the paper gives no step). A ROI of the unknown object is right
  before learning when flagged unknown, after learning when named. Default (criterion "<= 60 s on 2
  cores", a protocol difference): 12 database products and 8 views; full: 51 products and 52 views.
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
learn: {methods: [odufinder], sources: [flagged_views, in_hand], views: {kind: yaw_ring, count: 12, elevation_deg: 10, radius_m: 0.6}}
methods:
  - name: p07_odufinder
    label: odufinder
quick:
  dataset: {categories: [box, can], instances_per_category: 2}
  camera: {width: 320, height: 240}
  scenes:
    - {name: scene_1, objects: [box_00, can_00, unknown_box_00], cameras: 1}
  learn: {views: {count: 4}}
default:
  dataset: {instances_per_category: 4}
  scenes:
    - {name: scene_1, objects: [box_00, can_00, bottle_00, unknown_box_00], cameras: 8}
