# Paper p15, Table I: VOSCH estimation time per point and per object, synthetic and real data; plus
# the classification times the paper states in Sec. III (LSM 0.1 ms, SVM < 50 ms for 63 objects).
id: p15_table1
title: "p15 Table I: VOSCH estimation time (synthetic and turntable sets) and LSM / SVM classification time"
task: p15_descriptor_timing
paper:
  citation: "Kanezaki, Marton, Pangercic, Harada, Kuniyoshi, Beetz, Rusu: Voxelized Shape and Color Histograms for RGB-D, IROS 2011 Workshop on Active Semantic Perception"
  source: "Table I, Sec. III"
  table:
    columns: [nrpoints, tpoint, tobject]
    "synthetic data (49 views of 49 objects)": [19124, "36 us", "0.69 s"]
    "real data (1512 views of 63 objects)": [4632, "57 us", "0.26 s"]
  published:
    - {quantity: "Table I synthetic: nrpoints", value: 19124, unit: "points", metric: "mean_points/vosch_lsm/synthetic"}
    - {quantity: "Table I synthetic: t_point", value: 36, unit: "us", metric: "t_point_us/vosch_lsm/synthetic", note: "2011 hardware",
      why: {kind: protocol, text: "a time on the paper's 2011 machine, which it does not name; ours is this machine"}}
    - {quantity: "Table I synthetic: t_object", value: 0.69, unit: "s", metric: "t_object_s/vosch_lsm/synthetic",
      why: {kind: protocol, text: "a time on the paper's 2011 machine, which it does not name; ours is this machine"}}
    - {quantity: "Table I real: nrpoints", value: 4632, unit: "points", metric: "mean_points/vosch_lsm/real",
      why: {kind: stand_in, text: "our rendered turntable views (0.8 m, 640 x 480, no table to segment) hold ~1.9x the paper's points per real Kinect cluster: 8875 measured here, 9069 at full size (README)"}}
    - {quantity: "Table I real: t_point", value: 57, unit: "us", metric: "t_point_us/vosch_lsm/real",
      why: {kind: protocol, text: "a time on the paper's 2011 machine, which it does not name; ours is this machine"}}
    - {quantity: "Table I real: t_object", value: 0.26, unit: "s", metric: "t_object_s/vosch_lsm/real",
      why: {kind: protocol, text: "a time on the paper's 2011 machine, which it does not name; ours is this machine"}}
    - {quantity: "Sec. III: LSM classification time (63 objects)", value: 0.1, unit: "ms", metric: "classify_ms/vosch_lsm/real",
      why: {kind: protocol, text: "a time on the paper's 2011 machine, which it does not name; ours is this machine"}}
    - {quantity: "Sec. III: SVM classification time (63 objects), upper bound", value: 50, unit: "ms", metric: "classify_ms/vosch_svm/real",
      why: {kind: protocol, text: "the paper gives an upper bound (under 50 ms); ours is below it"}}
stand_in_note: >-
  Synthetic set: the 49 whole-shape clouds of fig4.yaml (19,124 points each, the paper's mean).
  Real-like set: the turntable views of the table2.yaml database (rendered, Kinect depth and colour noise as in table2.yaml; our mean
  point count is reported next to the paper's 4632), the paper's size: 1512 views (15 degree
  steps at 640 x 480), every view timed. Times are this
  machine's wall clock (run with --threads 1 for uncontended numbers); the paper's are 2011
  hardware. t_point = total descriptor time / total points, as the paper defines it; t_object is
  the median per cloud. Classification time = the method's "classify" stage against every
  database class (63), after the descriptor.
seed: 1
synthetic: {points_per_object: 19124, examples_per_object: 1}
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
timing: {real_view_stride: 1}
methods:
  - {name: p15_vosch_lsm, label: vosch_lsm, descriptor: VOSCH, classifier: LSM}
  - {name: p15_vosch_svm, label: vosch_svm, descriptor: VOSCH, classifier: SVM}
quick:
  synthetic: {points_per_object: 800}
  database:
    procedural:
      categories: [can, box]
      variants: 1
    ycb: []
    lookalikes: []
  turntable: {step_deg: 90, width: 160, height: 120}
  timing: {real_view_stride: 1}
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): the 63-object
# database at 90-degree turntable steps (4 views per object, 252 views trained on instead of 1512, the
# training floor) and every 2nd of them timed (real_view_stride 2: 126 views); every synthetic cloud and
# method kept. Table I reports times, not proportions. It measured 56 CPU-s (189 s wall on the shared
# machine, so its times are ~4x the idle ones) at --threads 2; p15 is over its 110 CPU-s share at the floor.
default:
  turntable: {step_deg: 90}
  timing: {real_view_stride: 2}
