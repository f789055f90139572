# Sanity experiment (issue 15, "Images"): object identification by image retrieval over procedurally
# textured products, SIFT matched by brute force with Lowe's ratio test against the vocabulary tree
# (Nister and Stewenius 2006) on the same SIFT features, under two blur and two lighting levels. It
# is the set-up of paper p07 (ODUfinder) and p11 on our data, and checks the image chain end to end:
# textures, textured rendering, camera effects, the two retrievers and the retrieval metrics. No
# paper table: nothing is "published".
id: sanity_textured_retrieval
title: "Textured retrieval: SIFT brute force vs vocabulary tree, 30 products x 42 views, blur x lighting"
suite: nightly  # a sanity check of the shared pieces, no paper table
task: image_retrieval
paper:
  citation: "perceptbench sanity check (no paper); set-up of p07 (ODUfinder) and issue 15"
  source: "Sanity experiment"
stand_in_note: >-
  Procedural products (boxes, cans, bottles with seeded label artwork) stand in for real textured
  objects; database images are clean renders from the 42 level-1 icosahedron views, query images
  are renders from 6 other views (a yaw ring at 20 degrees elevation, offset 15 degrees) taken
  through the condition's camera effects and lighting. The blur and lighting levels were set before
  any run: a pillbox of 2 px radius (a webcam focused ~10 cm off at table-top range) and a light at
  40 % intensity (1.3 stops under the database lighting).
seed: 1
dataset:
  kind: product_textures
  categories: [box, can, bottle]
  instances_per_category: 10
database_views: {kind: icosahedron_vertices, level: 1, radius_m: 0.6}
query_views: {kind: yaw_ring, count: 6, elevation_deg: 20, yaw_offset_deg: 15, radius_m: 0.6}
camera: {width: 640, height: 480}
conditions:
  sharp_bright: {}
  blurred_bright: {camera_effects: {defocus_radius_px: 2.0}}
  sharp_dim: {lighting: {intensity: 0.4}}
  blurred_dim: {camera_effects: {defocus_radius_px: 2.0}, lighting: {intensity: 0.4}}
query_condition: sharp_bright
protocol:
  sweep:
    key: query_condition
    name: condition
    values: [sharp_bright, blurred_bright, sharp_dim, blurred_dim]
    label: "query condition (blur x lighting)"
top_k: 5
methods:
  # Lowe's ratio test per database image (methods/baselines/opencv_images/bf_ratio_retriever.h).
  - name: opencv_bf_ratio
    label: sift_bf_ratio
    params: {detector: {features: sift}, ratio: 0.8}
  # Nister and Stewenius' k = 10, L = 6, L1 scoring, TF-IDF (ODUfinder's set-up).
  - name: vocabulary_tree
    label: sift_vocabulary_tree
    params: {detector: {features: sift}, tree: {branching: 10, depth: 6, norm: l1, weighting: tf_idf}}
quick:
  dataset: {categories: [box, can], instances_per_category: 2}
  database_views: {level: 0}
  query_views: {count: 1}
  camera: {width: 320, height: 240}
  methods:
    - name: opencv_bf_ratio
      label: sift_bf_ratio
      params: {detector: {features: sift}, ratio: 0.8}
    - name: vocabulary_tree
      label: sift_vocabulary_tree
      params: {detector: {features: sift}, tree: {branching: 4, depth: 3}}
# Size `default` (criterion: README, "Three sizes"): every category, method and condition and the 42
# database views; 2 objects per category and 3 query views, so the file runs in under 60 s on 2 cores
# (3 objects per category and 2 query views took 74 s; the database's SIFT features dominate).
default:
  dataset: {instances_per_category: 2}
  query_views: {count: 3}
