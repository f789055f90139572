# Paper p01's segmentation stage (Sec. IV-B: dominant plane extraction + Euclidean clustering [9])
# scored on real Kinect v1 table-top scenes with ground-truth object segments (mOSD).
id: p01_osd_segmentation
title: "p01 segmentation stage on 20 real Kinect scenes (mOSD): precision/recall at IoU >= 0.5"
suite: nightly  # a study beyond the paper's own tables (README, "Three sizes")
task: p01_osd_segmentation
paper:
  citation: "A. Aldoma, M. Vincze, R. B. Rusu: 0-Order Affordances through CAD-Model Recognition and 6DOF Pose Estimation (2011)"
  source: "Sec. IV-B segmentation (no number in the paper)"
stand_in_note: >-
  The paper gives no segmentation numbers and no thresholds; the thresholds are those of the
  synthetic experiments (plane 1 cm, clusters 2 cm). Data: the 20 learn scenes of the modified
  Object Segmentation Database in ../shared/data/osd/learn (boxes, stacked boxes, occluded
  objects, cylindric objects). Without the data every row is skipped with the missing path.
  Beyond the paper, two PCL segmenters run on the same scenes at PCL's demo / example values
  (table osd_head_to_head). The recognition experiments (table1, table1_randomized, the occlusion
  sweep, YCB) keep p01's plane + Euclidean clusters, by these numbers (default = full, 2026-12-24):
  no segmenter finds more objects than it beyond the intervals (recall Euclidean 0.80 [0.68, 0.89],
  organized 0.86 [0.74, 0.93], LCCP 0.86 [0.74, 0.93] of 51 objects); it has the best precision
  (0.82, organized 0.80, LCCP 0.43: LCCP splits curved and occluded objects, 65 clusters for the 20
  cylindric objects, and each extra cluster is one more false recognition query); and the others'
  gain is on stacked boxes (recall 0.40 / 0.70 / 0.90 of 10 objects), a case the recognition
  scenes exclude (objects placed >= 3 cm apart, min_gap_m). It is also the paper's own stage.
seed: 1
segmentation: {plane_distance_m: 0.01, cluster_tolerance_m: 0.02, min_cluster_points: 150}
# Head to head (issue 19, beyond the paper): p01's plane + Euclidean clusters, PCL's organized
# multi-plane segmentation + connected components (edge-aware plane comparator, Euclidean cluster
# comparator) and supervoxels + LCCP above the same plane. Every other value is the PCL demo's /
# example's (methods/common/organized_segmentation.h, lccp_segmentation.h); min_cluster_points is the
# Euclidean segmenter's 150 for all three (the demo keeps > 1000, the LCCP example every segment), so
# the comparison is of the grouping, not of the size floor. The height band above the plane is the
# `segmentation:` block's for all three.
segmenters: [p01_tabletop_segmentation, pcl_organized_segmentation, pcl_lccp_segmentation]
organized_segmentation: {min_cluster_points: 150}
lccp_segmentation: {min_cluster_points: 150}
scenes: [0, 3, 6, 9, 12, 15, 17, 19, 21, 23, 25, 27, 29, 31, 33, 35, 37, 39, 41, 43]
evaluation: {iou_threshold: 0.5, overlap_fraction: 0.1}
quick:
  scenes: [0, 25, 33]
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): as written (the
# 20 mOSD scenes); it runs in under 60 s (README, Measured).
default: {}
