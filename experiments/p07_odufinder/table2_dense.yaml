# Paper p07 (ODUfinder) Table II on denser packaging (beyond the paper; a study of the stand-in): the
# file p07_table2 with every product's label artwork in the "dense" style (datasets/textures/
# label_artwork.h: the rich artwork plus an ingredients panel, a nutrition table and more small print),
# whose database images come nearer the paper's keypoint density (Table I: Semantic3D ~382 SIFT
# features an image; p07_table2's rich artwork holds 106). Everything else as p07_table2: its scenes,
# Mode A segmentation, methods and sizes. The question: is the too-sparse stand-in database what keeps
# Table II at its floor? The style's criterion is that density (features per database image), not
# this file's success rates.
id: p07_table2_dense
title: "p07 Table II on dense packaging artwork (the stand-in's keypoint density nearer the paper's)"
task: p07_retrieval
suite: nightly
paper:
  citation: "D. Pangercic, V. Haltakov, M. Beetz: Fast and Robust Object Detection in Household Environments Using Vocabulary Trees with SIFT Descriptors (IROS 2011 workshop; title and authors not in the collection's text)"
  source: "Table II"
  published:
    - {quantity: "Table II total: 99 views, 17 failures", value: 82.8, unit: "%", metric: "success_rate_pct/odufinder/total",
      why: {kind: stand_in, text: "with dense artwork the database images hold 320 keypoints (default size: boxes 659, cans 224, bottles 76; paper ~382) and ODUfinder's ROI top-1 with the flag aside rises from 5 % (p07_table2) to 12 % (41 ROIs), but every view still fails: most kitchen ROIs of cans and bottles (0.4-1.8 m away) are too small for a cluster of 30 keypoints, so a view with one of them fails; the binding limit is the query side"}}
    - {quantity: "Table I: Semantic3D features per database image (65,000 / 170)", value: 382.4, unit: "keypoints", metric: "database_keypoints_per_image", note: "libsiftfast in the paper, cv::SIFT defaults here",
      why: {kind: stand_in, text: "the dense artwork, framed like catalogue photos (90 % of the image height): boxes 659, cans 224, bottles 76 keypoints an image (rich artwork, p07_table2: 187 / 86 / 45)"}}
stand_in_note: >-
  p07_table2's stand-in (its note describes the data), with the products' label artwork in the dense
  style. Default (nightly, criterion "<= 60 s on 2 cores"): 12 products (48 images) and 6 / 3 / 4 / 3
  views, as p07_table2.
seed: 7
dataset: {kind: product_textures, categories: [box, can, bottle], instances_per_category: 17, style: dense}
unknown_objects: {categories: [box], instances_per_category: 1, seed: 1001, style: dense}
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
