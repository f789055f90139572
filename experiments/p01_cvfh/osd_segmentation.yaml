# Paper p01's segmentation stage (Sec. IV-B: dominant plane extraction + Euclidean clustering [9])
# scored on real Kinect v1 table-top scenes with ground-truth object segments (mOSD).
id: p01_osd_segmentation
title: "p01 segmentation stage on 20 real Kinect scenes (mOSD): precision/recall at IoU >= 0.5"
task: p01_osd_segmentation
paper:
  citation: "A. Aldoma, M. Vincze, R. B. Rusu: 0-Order Affordances through CAD-Model Recognition and 6DOF Pose Estimation (2011)"
  source: "Sec. IV-B segmentation (no number in the paper)"
stand_in_note: >-
  The paper gives no segmentation numbers and no thresholds; the thresholds are those of the
  synthetic experiments (plane 1 cm, clusters 2 cm). Data: the 20 learn scenes of the modified
  Object Segmentation Database in ../shared/data/osd/learn (boxes, stacked boxes, occluded
  objects, cylindric objects). Stacked and touching objects are expected to be under-segmented
  by Euclidean clustering. Without the data every row is skipped with the missing path.
seed: 1
segmentation: {plane_distance_m: 0.01, cluster_tolerance_m: 0.02, min_cluster_points: 150}
scenes: [0, 3, 6, 9, 12, 15, 17, 19, 21, 23, 25, 27, 29, 31, 33, 35, 37, 39, 41, 43]
evaluation: {iou_threshold: 0.5, overlap_fraction: 0.1}
quick:
  scenes: [0, 25, 33]
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): as written (the
# 20 mOSD scenes); it runs in under 60 s (README, Measured).
default: {}
