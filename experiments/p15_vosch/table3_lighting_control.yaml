# Beyond the paper: a control for Table III's condition (d). In table3.yaml every descriptor, the
# colour-blind VFH / CVFH / ESF too, lands near 30% in (d), so the drop cannot be told apart from the
# difficulty of (d)'s object set. Here the same scene (same objects, poses and sensor noise: scene_of)
# is classified under the altered light, under the standard light of the training views, and under
# each part of the change alone (direction + ambient, colour, intensity), to see which part matters.
id: p15_table3_lighting_control
title: "p15 Table III (d) control: the altered-lighting scene vs the same scene in standard light"
suite: nightly  # a study beyond the paper's own tables (README, "Three sizes")
task: p15_novel_views
paper:
  citation: "Kanezaki, Marton, Pangercic, Harada, Kuniyoshi, Beetz, Rusu: Voxelized Shape and Color Histograms for RGB-D, IROS 2011 Workshop on Active Semantic Perception"
  source: "Table III, row (d); the control row is ours"
  # "Table III <condition | total>, <descriptor> + <classifier>": the paper's cell, shown next to ours
  # in tables/table3_vs_paper.csv (p15_novel_views reads the cells by these quantities).
  published:
    - {quantity: "Table III d_lighting, GRSD2 + LSM", value: 5.6, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III d_lighting, C3-HLAC + LSM", value: 50, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III d_lighting, ConVOSCH + LSM", value: 50, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III d_lighting, GRSD2 + SVM", value: 22.2, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III d_lighting, C3-HLAC + SVM", value: 88.9, unit: "%", note: "see tables/table3_vs_paper.csv"}
    - {quantity: "Table III d_lighting, VOSCH + LSM", value: 61.1, unit: "%", metric: "accuracy_pct/vosch_lsm_c50/d_lighting", note: "the paper's value is its best c; ours is c = 50 fixed",
      why: {kind: stand_in, text: "our altered light (side direction, ambient 0.15, warm, 80 %) for the paper's undescribed change: the same views give 50.0 under the training light (d_control, within 11 points of the paper) and 38.9 under the light direction alone (d_direction), at size default with c = 50 fixed"}}
    - {quantity: "Table III d_lighting, VOSCH + SVM", value: 72.2, unit: "%", metric: "accuracy_pct/vosch_svm/d_lighting",
      why: {kind: open, text: "not established. Known: the altered light costs 28 points (55.6 under the training light, d_control, at size default; 44.4 at full size before the Kinect colour model, README); the remaining 17 points are not explained"}}
    - {quantity: "Table III d_lighting, ConVOSCH + SVM", value: 88.9, unit: "%", metric: "accuracy_pct/convosch_svm/d_lighting",
      why: {kind: stand_in, text: "our altered light (side direction, ambient 0.15, warm, 80 %) for the paper's undescribed change: the same views give 55.6 under the training light and 22.2 under the light direction alone (d_control, d_direction, size default; 83.3 and 38.9 at full size before the Kinect colour model, README)"}}
stand_in_note: >-
  As table3.yaml (the same database, viewpoints, camera, segmentation and models), with two
  conditions: d_lighting exactly as table3.yaml's (d), and d_control, the same objects in the same
  poses with the same Kinect depth and colour noise (scene_of: d_lighting; the colour noise comes
  from the same stream and is applied after each condition's light) lit as the turntable training views. The
  difference between the rows is the effect of the lighting change alone. Three more conditions
  apply one part of table3.yaml's change each, on the same scene: d_direction (light from the side,
  ambient 0.15, white, full intensity), d_colour (the warm colour [1.0, 0.8, 0.55] only), d_intensity
  (80% intensity only); the Total row pools all five and has no meaning of its own. LSM with c fixed in
  advance (Table II's: 50, 10 for GRSD2) only: no selection of c on the test views.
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
  - name: d_lighting
    label: "(d) diff. light"
    objects: [mug_00, bottle_00, ycb_cracker_box, ycb_master_chef_can, cylinder_00, ycb_mustard_bottle]
    lighting: {direction_cam: [-1.0, 0.2, 0.4], ambient: 0.15, colour: [1.0, 0.8, 0.55], intensity: 0.8}
  - name: d_control
    label: "(d) objects, standard light"
    objects: [mug_00, bottle_00, ycb_cracker_box, ycb_master_chef_can, cylinder_00, ycb_mustard_bottle]
    scene_of: d_lighting
  - name: d_direction
    label: "(d) objects, side light + ambient 0.15 only"
    objects: [mug_00, bottle_00, ycb_cracker_box, ycb_master_chef_can, cylinder_00, ycb_mustard_bottle]
    lighting: {direction_cam: [-1.0, 0.2, 0.4], ambient: 0.15}
    scene_of: d_lighting
  - name: d_colour
    label: "(d) objects, warm light colour only"
    objects: [mug_00, bottle_00, ycb_cracker_box, ycb_master_chef_can, cylinder_00, ycb_mustard_bottle]
    lighting: {colour: [1.0, 0.8, 0.55]}
    scene_of: d_lighting
  - name: d_intensity
    label: "(d) objects, 80% intensity only"
    objects: [mug_00, bottle_00, ycb_cracker_box, ycb_master_chef_can, cylinder_00, ycb_mustard_bottle]
    lighting: {intensity: 0.8}
    scene_of: d_lighting
viewpoints:
  - {azimuth_deg: 0, height_m: 1.4, distance_m: 0.9}
  - {azimuth_deg: 125, height_m: 1.25, distance_m: 1.0}
  - {azimuth_deg: 235, height_m: 1.55, distance_m: 0.8}
camera: {width: 640, height: 480, noise: kinect, rgb_noise: kinect}
methods:
  - {name: p15_grsd2_lsm, label: grsd2_lsm_c10, descriptor: GRSD2, classifier: LSM, params: {pca_dims: 0, subspace_dims: 10}}
  - {name: p15_c3hlac_lsm, label: c3hlac_lsm_c50, descriptor: C3-HLAC, classifier: LSM, params: {pca_dims: 100, subspace_dims: 50}}
  - {name: p15_convosch_lsm, label: convosch_lsm_c50, descriptor: ConVOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 50}}
  - {name: p15_vosch_lsm, label: vosch_lsm_c50, descriptor: VOSCH, classifier: LSM, params: {pca_dims: 100, subspace_dims: 50}}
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
    - name: d_lighting
      label: "(d) diff. light"
      objects: [box_00, box_00_gbr, can_00]
      lighting: {direction_cam: [-1.0, 0.2, 0.4], ambient: 0.15, colour: [1.0, 0.8, 0.55], intensity: 0.8}
    - {name: d_control, label: "(d) objects, standard light", objects: [box_00, box_00_gbr, can_00], scene_of: d_lighting}
    - {name: d_colour, label: "(d) objects, warm light colour only", objects: [box_00, box_00_gbr, can_00], lighting: {colour: [1.0, 0.8, 0.55]}, scene_of: d_lighting}
  viewpoints:
    - {azimuth_deg: 0, height_m: 1.4, distance_m: 0.9}
  camera: {width: 320, height: 240}
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): all 5 x 18
# test views (the size of table3.yaml's (d), below 93) and every method; the database trained at
# 90-degree turntable steps (4 views per object, 252 views instead of 1512, the training floor), so
# accuracies are lower than at full size.
default:
  turntable: {step_deg: 90}
