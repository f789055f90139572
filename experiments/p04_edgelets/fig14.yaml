# Paper p04, Sec. IV-D and Fig. 14: depth background subtraction gives search regions; the 2D detector searches the
# edges inside each region and aligns the matched view's cloud; VFH on the cluster is "easily corrupted by the
# presence of occluding or touching objects". The paper shows 3 clusters (Fig. 14: VFH right only for the occluded
# screwdriver, "confused in the two other cases"; "the mismatch score doubles as the point cloud is occluded").
#
# Protocol (family p04_clusters, experiments/families/p04_edgelets/p04_clusters.h): per condition, frames of one
# target (the ten tools in turn) on the rendered table from a robot-head camera; the empty table's depth from the
# same camera is the background (methods/p04_edgelets/depth_regions.h: pixels closer by > 3 mm, 8-connected
# components of >= 100 px, boxes grown by 5 px). The target's cluster is the component holding most of its pixels.
#   isolated  the target alone;
#   occluded  an untrained household distractor placed by MakeTabletopScene as its occluder (within 15 cm in front),
#             30-80 % of the target visible, and in the target's cluster;
#   touching  the same neighbour placed within 2 cm in front, >= 90 % of the target visible, in one cluster with it
#             (a scene whose cluster does not hold both is redrawn with a new neighbour, up to 60 times).
# VFH: pcl_vfh_nn with the histogram intersection mismatch (the paper's), trained on the training views' segmented
# clouds; its pose is the nearest view's, moved onto the cluster's centroid (pcl_vfh_nn_pose's rule). Edgelets:
# p04_edgelets at the operating point (eps 0.0628, soft bins 0.25; methods/README.md) searched in every region of the
# frame (DetectInRegions), right when a detection of the target's label overlaps its visible box at IoU >= 0.5;
# its pose: the matched view's cloud turned by H' about its centroid at the explained edgelets' median depth.
id: p04_fig14
title: "p04 Fig. 14 / Sec. IV-D: VFH on depth clusters (isolated, occluded, touching) vs edgelets in the cluster boxes; poses"
suite: nightly  # the floor of 39 frames per condition (117 frames) takes 19.5 CPU-s, over the 6 s left of p04's share
task: p04_clusters
paper:
  citation: "Edgelet constellations for scalable detection of multiple texture-minimal objects (p04; title and authors not printed in our copy)"
  source: "Sec. IV-D, Figs. 1, 12, 14"
  claims:
    - id: vfh_degrades_when_occluded
      statement: "Sec. IV-D, Fig. 14: VFH on the cluster is corrupted by occluding objects (top-1 rate isolated above occluded)"
      higher: {name: "VFH isolated", successes: correct/vfh/isolated, n: frames/vfh/isolated}
      than: {name: "VFH occluded", successes: correct/vfh/occluded, n: frames/vfh/occluded}
    - id: vfh_degrades_when_touching
      statement: "Sec. IV-D, Fig. 14: VFH on the cluster is corrupted by touching objects (top-1 rate isolated above touching)"
      higher: {name: "VFH isolated", successes: correct/vfh/isolated, n: frames/vfh/isolated}
      than: {name: "VFH touching", successes: correct/vfh/touching, n: frames/vfh/touching}
    - id: edgelets_beat_vfh_when_occluded
      statement: "Sec. IV-D, Fig. 14: the path-based detector still detects the object when the cluster holds an occluding object, VFH does not (edgelets' detection rate above VFH's top-1 rate, occluded)"
      higher: {name: "edgelets occluded", successes: correct/edgelets/occluded, n: frames/edgelets/occluded}
      than: {name: "VFH occluded", successes: correct/vfh/occluded, n: frames/vfh/occluded}
    - id: edgelets_beat_vfh_when_touching
      statement: "Sec. IV-D, Fig. 14: the path-based detector still detects the object when the cluster holds a touching object, VFH does not (edgelets' detection rate above VFH's top-1 rate, touching)"
      higher: {name: "edgelets touching", successes: correct/edgelets/touching, n: frames/edgelets/touching}
      than: {name: "VFH touching", successes: correct/vfh/touching, n: frames/vfh/touching}
stand_in_note: >-
  The paper's clusters are three real Kinect scenes of its tools; ours are rendered table-top frames of the
  procedural tools (clean depth, so the background subtraction is exact where the paper's was "not perfect"), with
  untrained household distractors as the occluding and touching neighbours. The paper shows the comparison
  qualitatively; here it is counted over 39 frames per condition at every size but quick.
seed: 14
objects: [parts_box, plier, wood, driver, wrench, stapler, e_driver, charger, hammer, block]
distractors: [box, book, can, cylinder, mug, bottle]
training:
  views: {kind: hemisphere, count: 20, radius_m: 0.85, min_elevation_deg: 10}  # count: without paper_view_counts
  paper_view_counts: true
images: {width: 640, height: 480}
clusters: {conditions: [isolated, occluded, touching], per_condition: 39, occluded_visible: [0.3, 0.8],
           touching_gap_m: 0.02, touching_visible_min: 0.9, attempts: 60}
depth_regions: {foreground_m: 0.003, min_area_px: 100, margin_px: 5}
evaluation: {iou_threshold: 0.5}
methods:
  - {name: p04_edgelets, label: edgelets, params: {eps: 0.0628, bin_margin: 0.25}}
  - {name: pcl_vfh_nn, label: vfh, params: {metric: histogram_intersection}}
# CI smoke test: seconds; 3 tools, 3 views each, 2 small frames per condition.
quick:
  objects: [plier, wood, stapler]
  training: {views: {count: 3}, paper_view_counts: false}
  images: {width: 320, height: 240}
  clusters: {per_condition: 2}
# No `default:` block (README, "Three sizes, two suites": a nightly file, <= 60 s): the file as written, the floor of
# 39 frames per condition, 117 in all (each proportion's Wilson half-width <= 15 points at p = 0.5), with Fig. 5's 786
# training views, takes 19.5 CPU-s, 30 s wall at --threads 2 on the shared machine (load ~5).
