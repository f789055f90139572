# Paper p07 (ODUfinder) Fig. 7's shelf photos under the camera conditions of the issue's shelf test (light
# change, blur, noise, JPEG, low resolution; issue 22, Data): every target of p07_fig7's catalogue alone on
# the shelf, photographed as in p07_fig7 and then degraded (renderers/sensors/camera_effects.h, seeded per
# view) or downsampled before the query. The paper's shelf photos are real hand-held phone-camera images; it
# names these conditions only through its examples (one wrong first match "due to the low resolution").
# Each condition's value is ours, a typical hand-held phone photo, chosen before any run: 40 % light
# (exposure -1.3 EV) and 1.4x light (+0.5 EV); a defocus pillbox of 2 px and a 6 px motion streak;
# sensor noise of a small phone sensor (full well 2000 e-, read noise 1 % of full scale); JPEG at quality
# 30; half the resolution (320 x 240).
id: p07_fig7_camera
title: "p07 Fig. 7 shelf photos under light change, blur, noise, JPEG and low resolution (ODUfinder vs the plain tree)"
task: p07_shelf
suite: nightly
paper:
  citation: "D. Pangercic, V. Haltakov, M. Beetz: Fast and Robust Object Detection in Household Environments Using Vocabulary Trees with SIFT Descriptors (IROS 2011 workshop; title and authors not in the collection's text)"
  source: "Fig. 7, Sec. V-C, Sec. VII-B (the shelf test's conditions; no numbers printed)"
stand_in_note: >-
  As p07_fig7: procedurally textured catalogue products, one frontal photo each on white; shelf views of
  the target alone from 0.4-0.5 m, +-30 degrees of yaw, 0-15 of elevation, Lambert shading (no highlights:
  the renderer has no specular term, so the paper's highlight failures are not reproduced). The camera
  conditions are applied to the rendered photo, not simulated in the optics.
seed: 7
camera: {width: 640, height: 480}
catalogue:
  products: {categories: [box, can, bottle], instances_per_category: 1167}
  views: {kind: yaw_ring, count: 1, elevation_deg: 0, radius_m: 0.6}
  frame_fill: 0.9
  background_grey: 1.0
methods:
  - {name: p07_odufinder, label: odufinder, params: {tree: {branching: 6, depth: 6}}}
  - {name: p07_odufinder, label: odufinder_whole_image_vote, params: {include_full_doc: true, tree: {branching: 6, depth: 6}}}
  - {name: p07_odufinder, label: vocabulary_tree_single, params: {scoring: single_document, tree: {branching: 6, depth: 6}}}
shelf: {targets: 300, distance_min_m: 0.4, distance_max_m: 0.5, yaw_max_deg: 30, elevation_max_deg: 15, gap_m: 0.01, background_grey: 0.5}
conditions:
  - {name: alone}
  - {name: dim_40pct, camera_effects: {exposure_ev: -1.3}}
  - {name: bright_140pct, camera_effects: {exposure_ev: 0.5}}
  - {name: defocus_2px, camera_effects: {defocus_radius_px: 2}}
  - {name: motion_6px, camera_effects: {motion_length_px: 6, motion_angle_deg: 30}}
  - {name: sensor_noise, camera_effects: {full_well_e: 2000, read_noise: 0.01}}
  - {name: jpeg_q30, camera_effects: {jpeg_quality: 30}}
  - {name: half_resolution, resolution_scale: 0.5}
tolerances: {}
timing_noise_ratio: 1.5
# CI smoke test: seconds; 9 products, 3 targets at 320 x 240.
quick:
  camera: {width: 320, height: 240}
  catalogue: {products: {instances_per_category: 3}}
  shelf: {targets: 3}
# default (nightly, <= 60 s a file): as p07_fig7's default, 150 products and 48 targets (95 % Wilson half-width
# <= 15 points per condition at p = 0.5), every condition.
default:
  catalogue: {products: {instances_per_category: 50}}
  shelf: {targets: 48}
