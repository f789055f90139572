# Paper p15, Table III: accuracy on 72 novel views (segmented table-top objects from three
# viewpoints) in five conditions, models trained on the whole turntable database (Table II's).
id: p15_table3
title: "p15 Table III: novel views, five conditions, GRSD2 / C3-HLAC / ConVOSCH / VOSCH with LSM and SVM"
task: p15_novel_views
paper:
  citation: "Kanezaki, Marton, Pangercic, Harada, Kuniyoshi, Beetz, Rusu: Voxelized Shape and Color Histograms for RGB-D, IROS 2011 Workshop on Active Semantic Perception"
  source: "Table III"
  # "Table III <condition | total>, <descriptor> + <classifier>": the paper's cell, shown next to ours
  # in tables/table3_vs_paper.csv (p15_novel_views reads the cells by these quantities).
  published:
    - {quantity: "Table III a_texture, GRSD2 + LSM", value: 16.7, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III a_texture, C3-HLAC + LSM", value: 75, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III a_texture, ConVOSCH + LSM", value: 91.7, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III a_texture, VOSCH + LSM", value: 83.3, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III b_no_texture, GRSD2 + LSM", value: 16.7, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III b_no_texture, C3-HLAC + LSM", value: 44.4, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III b_no_texture, ConVOSCH + LSM", value: 61.1, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III b_no_texture, VOSCH + LSM", value: 44.4, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III c_similar_shape, GRSD2 + LSM", value: 5.6, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III c_similar_shape, C3-HLAC + LSM", value: 33.3, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III c_similar_shape, ConVOSCH + LSM", value: 44.4, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III c_similar_shape, VOSCH + LSM", value: 55.6, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III d_lighting, GRSD2 + LSM", value: 5.6, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III d_lighting, C3-HLAC + LSM", value: 50, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III d_lighting, ConVOSCH + LSM", value: 50, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III d_lighting, VOSCH + LSM", value: 61.1, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III e_rotation, GRSD2 + LSM", value: 16.7, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III e_rotation, C3-HLAC + LSM", value: 16.7, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III e_rotation, ConVOSCH + LSM", value: 16.7, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III e_rotation, VOSCH + LSM", value: 100, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III total, GRSD2 + LSM", value: 11.1, unit: "%", metric: "table3_pct/GRSD2/LSM/total"}
    - {quantity: "Table III total, C3-HLAC + LSM", value: 45.8, unit: "%", metric: "table3_pct/C3-HLAC/LSM/total"}
    - {quantity: "Table III total, ConVOSCH + LSM", value: 55.6, unit: "%", metric: "table3_pct/ConVOSCH/LSM/total"}
    - {quantity: "Table III total, VOSCH + LSM", value: 63.9, unit: "%", metric: "table3_pct/VOSCH/LSM/total",
      why: {kind: open, text: "not established: 49.3 at size default (best c, chosen per cell on the test views as the paper); every c >= 40 gives 40.3, as the eigenvalue cut keeps each class at its numerical rank. Known: size default trains on 4 views per object; C3-HLAC and ConVOSCH + LSM are within 10 points of the paper on the same views (46.3, 49.3)"}}
    - {quantity: "Table III a_texture, GRSD2 + SVM", value: 50, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III a_texture, C3-HLAC + SVM", value: 75, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III a_texture, ConVOSCH + SVM", value: 83.3, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III a_texture, VOSCH + SVM", value: 66.7, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III b_no_texture, GRSD2 + SVM", value: 44.4, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III b_no_texture, C3-HLAC + SVM", value: 66.7, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III b_no_texture, ConVOSCH + SVM", value: 61.1, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III b_no_texture, VOSCH + SVM", value: 61.1, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III c_similar_shape, GRSD2 + SVM", value: 22.2, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III c_similar_shape, C3-HLAC + SVM", value: 61.1, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III c_similar_shape, ConVOSCH + SVM", value: 72.2, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III c_similar_shape, VOSCH + SVM", value: 77.8, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III d_lighting, GRSD2 + SVM", value: 22.2, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III d_lighting, C3-HLAC + SVM", value: 88.9, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III d_lighting, ConVOSCH + SVM", value: 88.9, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III d_lighting, VOSCH + SVM", value: 72.2, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III e_rotation, GRSD2 + SVM", value: 0, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III e_rotation, C3-HLAC + SVM", value: 16.7, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III e_rotation, ConVOSCH + SVM", value: 33.3, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III e_rotation, VOSCH + SVM", value: 50, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III total, GRSD2 + SVM", value: 30.6, unit: "%", metric: "table3_pct/GRSD2/SVM/total",
      why: {kind: protocol, text: "size default trains on 4 views per object (90-degree steps) instead of 24; at full size 26.9 (README), within 10 points of the paper"}}
    - {quantity: "Table III total, C3-HLAC + SVM", value: 68.1, unit: "%", metric: "table3_pct/C3-HLAC/SVM/total",
      why: {kind: protocol, text: "size default trains on 4 views per object (90-degree steps) instead of 24; at full size 61.2 (README), within 10 points of the paper"}}
    - {quantity: "Table III total, ConVOSCH + SVM", value: 72.2, unit: "%", metric: "table3_pct/ConVOSCH/SVM/total",
      why: {kind: protocol, text: "size default trains on 4 views per object (90-degree steps) instead of 24; at full size 65.7 (README), within 10 points of the paper"}}
    - {quantity: "Table III total, VOSCH + SVM", value: 68.1, unit: "%", metric: "table3_pct/VOSCH/SVM/total",
      why: {kind: open, text: "not established: LIBSVM trained to convergence (tolerance 1e-3) gives 49.3 at size default, the same as OpenCV's capped SVM gave; 53.7 at full size before (README). Known: size default trains on 4 views per object; C3-HLAC and ConVOSCH + SVM are 56.7 and 61.2 on the same views"}}
    - {quantity: "Table III total, GRSD2 + LSM with c = 10 fixed in advance (no selection on the test views)", value: 11.1, unit: "%", metric: "table3_fixed_pct/GRSD2/LSM/total", note: "the paper's value is its best c, chosen on the test data"}
    - {quantity: "Table III total, C3-HLAC + LSM with c = 50 fixed in advance (no selection on the test views)", value: 45.8, unit: "%", metric: "table3_fixed_pct/C3-HLAC/LSM/total", note: "the paper's value is its best c, chosen on the test data"}
    - {quantity: "Table III total, ConVOSCH + LSM with c = 50 fixed in advance (no selection on the test views)", value: 55.6, unit: "%", metric: "table3_fixed_pct/ConVOSCH/LSM/total", note: "the paper's value is its best c, chosen on the test data",
      why: {kind: protocol, text: "the paper's value is its best c per cell, chosen on the test views; ours is c = 50 fixed in advance (41.8); the paper's selection on the same views gives 49.3 (this file's table3_pct row), within 10 points"}}
    - {quantity: "Table III total, VOSCH + LSM with c = 50 fixed in advance (no selection on the test views)", value: 63.9, unit: "%", metric: "table3_fixed_pct/VOSCH/LSM/total", note: "the paper's value is its best c, chosen on the test data",
      why: {kind: protocol, text: "the paper's value is its best c per cell, chosen on the test views; ours is c = 50 fixed in advance (40.3); the paper's selection on the same views gives 49.3 (this file's table3_pct row)"}}
    - {quantity: "Table III total, VFH + NN (head-to-head)", value: null, unit: "%", metric: "table3_pct/VFH/NN/total", note: "not in the paper: baseline on the same clusters"}
stand_in_note: >-
  The paper's novel-view Kinect scenes are not published. Ours: the Table II database stand-in (see
  table2.yaml) trained on all its turntable views; one table-top scene per condition
  (MakeTabletopScene: objects upright with random yaw, or on a random stable face for (e)), seen
  from three robot-head viewpoints (0/125/235 degrees azimuth, 1.25-1.55 m eye height, 0.8-1.0 m
  away), Kinect v1 depth noise and, as the paper's data is real Kinect colour, the Kinect colour
  camera model (rgb_noise: kinect, applied after the condition's light; see table2.yaml), in the
  training views and the scenes alike. The paper's 72 test views split as 12/18/18/18/6 (from its percentages):
  (a) 4 objects, (b)-(d) 6 objects, (e) 2 objects, each seen 3 times. Segmentation: RANSAC plane
  (1 cm), points more than 1 cm above it, Euclidean clusters (2 cm); an object without a cluster
  of its own counts as a miss. (d) changes the light direction (from the side), ambient 0.15, and
  a warm light colour at 80% intensity, the colour applied after rendering (exact for the
  renderer's Lambertian shading). LSM's c: the paper "tested all the choices with a break for ten
  (10, 20, ...) ... and set the best one", i.e. it selected c on the test data; we list c = 10..90
  (d = 100; GRSD2: c = 10 of its 20 bins) and tables/table3.csv reports the best c per cell (each
  condition and the total chosen on its own views, as the paper), while tables/table3_fixed_c.csv
  reports c fixed in advance (Table II's: 50, 10 for GRSD2; fixed_entries) with no selection on the
  test data; tables/table3_vs_paper.csv gives both next to the paper's value. Sizes are the paper's:
  the database is trained from the whole Table II turntable set (15 degree steps, 640 x 480, 1512
  views), and the 72 test views of the paper's 12/18/18/18/6 split; each view is voxelised once for
  all 33 method entries (descriptor_cache). Head-to-head (not in the paper): vfh_nn (PCL VFH +
  nearest view), cvfh_nn and esf_nn (p01's CVFH and seeded ESF, nearest training view under p01's
  Eq. 7 metric; CVFH takes the minimum over region pairs); their descriptors too are computed once
  per view (descriptor_cache).
seed: 1
database:
  procedural:
    categories: [cylinder, can, ball, box, book, open_box, mug, cup, bowl, plate, bottle, cone, torus, die]
    variants: 3
  ycb: [YcbCrackerBox, YcbFoamBrick, YcbGelatinBox, YcbMasterChefCan, YcbMustardBottle, YcbPottedMeatCan,
        YcbPowerDrill, YcbTomatoSoupCan, YcbBanana, YcbScissors]
  lookalikes:
    - {base: box_00, permutation: gbr}
    - {base: box_01, permutation: brg}
    - {base: book_00, permutation: gbr}
    - {base: can_00, permutation: gbr}
    - {base: can_01, permutation: brg}
    - {base: bottle_00, permutation: gbr}
    - {base: mug_00, permutation: gbr}
    - {base: cup_01, permutation: brg}
    - {base: ycb_cracker_box, permutation: gbr}
    - {base: ycb_gelatin_box, permutation: brg}
    - {base: ycb_tomato_soup_can, permutation: gbr}
turntable: {step_deg: 15, elevation_deg: 40, radius_m: 0.8, width: 640, height: 480, noise: kinect, rgb_noise: kinect}
conditions:
  - {name: a_texture, label: "(a) texture", objects: [die_00, can_00, book_00, ycb_banana]}
  - {name: b_no_texture, label: "(b) no texture", objects: [ball_00, bowl_00, cup_00, cone_00, torus_00, ycb_foam_brick]}
  - {name: c_similar_shape, label: "(c) sim. shape", objects: [box_00, box_00_gbr, can_01, can_01_brg, ycb_gelatin_box, ycb_gelatin_box_brg]}
  - name: d_lighting
    label: "(d) diff. light"
    objects: [mug_00, bottle_00, ycb_cracker_box, ycb_master_chef_can, cylinder_00, ycb_mustard_bottle]
    lighting: {direction_cam: [-1.0, 0.2, 0.4], ambient: 0.15, colour: [1.0, 0.8, 0.55], intensity: 0.8}
  - {name: e_rotation, label: "(e) arb. rotation", objects: [book_01, ycb_potted_meat_can], upright: false}
viewpoints:
  - {azimuth_deg: 0, height_m: 1.4, distance_m: 0.9}
  - {azimuth_deg: 125, height_m: 1.25, distance_m: 1.0}
  - {azimuth_deg: 235, height_m: 1.55, distance_m: 0.8}
camera: {width: 640, height: 480, noise: kinect, rgb_noise: kinect}
methods:
  # LSM: d = 100 (GRSD2 uncompressed, 20 bins); c = 10, 20, ..., 90 per descriptor as the paper tested
  # ("with a break for ten"; c = 100 = d would span the whole space); GRSD2 only c = 10 (c = 20 spans
  # all its 20 bins). table3 reports the best c per cell (chosen on the test views, as the paper);
  # fixed_entries below name the c fixed in advance (Table II's: 50, 10 for GRSD2), table3_fixed_c.
  - {name: p15_grsd2_lsm, label: grsd2_lsm_c10, descriptor: GRSD2, classifier: LSM, params: {pca_dims: 0, subspace_dims: 10}}
  - {name: p15_c3hlac_lsm, label: c3hlac_lsm_c10, descriptor: C3-HLAC, classifier: LSM, params: {pca_dims: 100, subspace_dims: 10}}
  - {name: p15_c3hlac_lsm, label: c3hlac_lsm_c20, descriptor: C3-HLAC, classifier: LSM, params: {pca_dims: 100, subspace_dims: 20}}
  - {name: p15_c3hlac_lsm, label: c3hlac_lsm_c30, descriptor: C3-HLAC, classifier: LSM, params: {pca_dims: 100, subspace_dims: 30}}
  - {name: p15_c3hlac_lsm, label: c3hlac_lsm_c40, descriptor: C3-HLAC, classifier: LSM, params: {pca_dims: 100, subspace_dims: 40}}
  - {name: p15_c3hlac_lsm, label: c3hlac_lsm_c50, descriptor: C3-HLAC, classifier: LSM, params: {pca_dims: 100, subspace_dims: 50}}
  - {name: p15_c3hlac_lsm, label: c3hlac_lsm_c60, descriptor: C3-HLAC, classifier: LSM, params: {pca_dims: 100, subspace_dims: 60}}
  - {name: p15_c3hlac_lsm, label: c3hlac_lsm_c70, descriptor: C3-HLAC, classifier: LSM, params: {pca_dims: 100, subspace_dims: 70}}
  - {name: p15_c3hlac_lsm, label: c3hlac_lsm_c80, descriptor: C3-HLAC, classifier: LSM, params: {pca_dims: 100, subspace_dims: 80}}
  - {name: p15_c3hlac_lsm, label: c3hlac_lsm_c90, descriptor: C3-HLAC, classifier: LSM, params: {pca_dims: 100, subspace_dims: 90}}
  - {name: p15_convosch_lsm, label: convosch_lsm_c10, descriptor: ConVOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 10}}
  - {name: p15_convosch_lsm, label: convosch_lsm_c20, descriptor: ConVOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 20}}
  - {name: p15_convosch_lsm, label: convosch_lsm_c30, descriptor: ConVOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 30}}
  - {name: p15_convosch_lsm, label: convosch_lsm_c40, descriptor: ConVOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 40}}
  - {name: p15_convosch_lsm, label: convosch_lsm_c50, descriptor: ConVOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 50}}
  - {name: p15_convosch_lsm, label: convosch_lsm_c60, descriptor: ConVOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 60}}
  - {name: p15_convosch_lsm, label: convosch_lsm_c70, descriptor: ConVOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 70}}
  - {name: p15_convosch_lsm, label: convosch_lsm_c80, descriptor: ConVOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 80}}
  - {name: p15_convosch_lsm, label: convosch_lsm_c90, descriptor: ConVOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 90}}
  - {name: p15_vosch_lsm, label: vosch_lsm_c10, descriptor: VOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 10}}
  - {name: p15_vosch_lsm, label: vosch_lsm_c20, descriptor: VOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 20}}
  - {name: p15_vosch_lsm, label: vosch_lsm_c30, descriptor: VOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 30}}
  - {name: p15_vosch_lsm, label: vosch_lsm_c40, descriptor: VOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 40}}
  - {name: p15_vosch_lsm, label: vosch_lsm_c50, descriptor: VOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 50}}
  - {name: p15_vosch_lsm, label: vosch_lsm_c60, descriptor: VOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 60}}
  - {name: p15_vosch_lsm, label: vosch_lsm_c70, descriptor: VOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 70}}
  - {name: p15_vosch_lsm, label: vosch_lsm_c80, descriptor: VOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 80}}
  - {name: p15_vosch_lsm, label: vosch_lsm_c90, descriptor: VOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 90}}
  - {name: p15_grsd2_svm, label: grsd2_svm, descriptor: GRSD2, classifier: SVM}
  - {name: p15_c3hlac_svm, label: c3hlac_svm, descriptor: C3-HLAC, classifier: SVM}
  - {name: p15_convosch_svm, label: convosch_svm, descriptor: ConVOSCH, classifier: SVM}
  - {name: p15_vosch_svm, label: vosch_svm, descriptor: VOSCH, classifier: SVM}
  - {name: pcl_vfh_nn, label: vfh_nn, descriptor: VFH, classifier: NN}
  - {name: p01_cvfh_nn, label: cvfh_nn, descriptor: CVFH, classifier: NN}
  - {name: p01_esf_nn, label: esf_nn, descriptor: ESF, classifier: NN}
fixed_entries: [grsd2_lsm_c10, c3hlac_lsm_c50, convosch_lsm_c50, vosch_lsm_c50]
quick:
  database:
    procedural:
      categories: [can, box, mug, ball]
      variants: 1
    ycb: [YcbMustardBottle]
    lookalikes:
      - {base: box_00, permutation: gbr}
  turntable: {step_deg: 90, width: 160, height: 120}
  conditions:
    - {name: b_no_texture, label: "(b) no texture", objects: [ball_00, mug_00]}
    - name: d_lighting
      label: "(d) diff. light"
      objects: [box_00, box_00_gbr, can_00]
      lighting: {direction_cam: [-1.0, 0.2, 0.4], ambient: 0.15, colour: [1.0, 0.8, 0.55], intensity: 0.8}
    - {name: e_rotation, label: "(e) arb. rotation", objects: [box_00], upright: false}
  viewpoints:
    - {azimuth_deg: 0, height_m: 1.4, distance_m: 0.9}
  camera: {width: 320, height: 240}
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): all 72 test
# views of the paper's split (its own sample, below the floor of 39 per condition, so nothing is cut)
# and every method entry; the database trained at 90-degree turntable steps (4 views per object, 252
# views instead of 1512, the training floor), so accuracies are lower than at full size. It measured
# 56 CPU-s (99 s wall on the shared machine, renders shared with table1.yaml and table2.yaml) at
# --threads 2; p15 is over its 110 CPU-s share at the floor.
default:
  turntable: {step_deg: 90}
