# Paper p10 Sec. II (issue 24 Experiments 2): the planar map its Algorithms 1 and 2 build from the
# Kinect frames of a mapping pass. Per frame the planes Algorithm 1 keeps (the paper: 3-8), per submap
# the planes Algorithm 2 merges (the paper: ~30), each submap plane against the building's true planes
# (normal and offset errors; a plane that matches none is clutter or a wrong plane: the furniture is
# in the frames, not in the truth), and the map's size per m^2 beside the paper's 2 MB for the Stata
# Center's 70,000 m^2 and beside an OctoMap of the same frames at 5 cm.
id: p10_map
title: "p10 Sec. II: the planar map of Algorithms 1 and 2 (planes per frame and submap, errors, bytes per m^2, OctoMap)"
task: p10_planar_map
paper:
  citation: "M. Fallon, J. Leonard: Robust 3D Monte Carlo Localization using an RGB-D Camera and a Semantic Building Model"
  source: "Sec. II-A, II-B"
  published:
    - {quantity: "planes per submap (Sec. II-B: 'typically about 30')", value: 30, unit: "planes",
       metric: "planes_per_submap/mapping/p10_algorithms_1_2",
       why: {kind: open, text: "not explained yet: ours keep ~4x as many (118); to test: whether Algorithm 2's 80 % overlap (candidate inside seed, the printed reading) rarely holds between partial views of one wall, which then stay apart"}}
    - {quantity: "map size: 2 MB for 70,000 m^2 (MB as 10^6 bytes)", value: 28.6, unit: "bytes/m^2",
       metric: "map_bytes_per_m2/mapping/p10_algorithms_1_2",
       why: {kind: open, text: "the paper gives no encoding (ours: map_size.h's); ours counts every one of 17 overlapping submaps per m^2 of one 405 m^2 floor, with ~4x the paper's planes a submap (the gap above)"}}
    - {quantity: "planes per frame (Sec. II-A: 3-8, a range)", unit: "planes",
       metric: "planes_per_frame/mapping/p10_algorithms_1_2"}
stand_in_note: >-
  The paper maps real Kinect frames of the Stata Center with LIDAR-SLAM poses. Ours: the procedural
  office floor of table1.yaml (furnished: the furniture is clutter the truth leaves out), rendered by
  OSMesa with the Kinect v1 noise model along the push cart's route, with the camera's exact poses;
  the true planes are the building's walls, floors and ceilings (worlds::StructureMesh, planes only).
  Submap centres every 5 m of the path (the paper does not say how it places them).
seed: 10
building: {num_floors: 1, cells_x: 10, cells_y: 3}
building_seed: 7
floor: 0
waypoints: {A: 1, B: 5, C: 7, D: 13, E: 10}
runs:
  - {name: mapping, platform: "Push Cart (mapping pass)", path: ACDBC, route: {speed_mps: 0.62, sensor_height_m: 1.0}}
seeds: 3
camera: {width: 640, height: 480}
mapping: {frame_stride: 1, submap_spacing_m: 5.0, octomap_resolution_m: 0.05}
tolerances: {}
timing_noise_ratio: 1.5
# CI smoke test: seconds; one seed, 40 frames (4 s) at 80 x 60.
quick:
  seeds: 1
  camera: {width: 80, height: 60}
  runs:
    - {name: mapping, platform: "Push Cart (mapping pass)", path: ACDBC, frames: 40, route: {speed_mps: 0.62, sensor_height_m: 1.0}}
# Size `default` (README, "Three sizes": p10's default-suite files share 70 s (110 CPU-s)): one seed (of
# 3; the seeds differ in the Kinect noise only) of the whole route at 160 x 120: 1399 frames, 17
# submaps; the matched fraction rests on the submaps' ~2000 planes (>= 39, the floor).
# Measured (2026-12-25, a machine at load ~8 on 2 cores): 21 CPU-s, 39 s wall.
default:
  seeds: 1
  camera: {width: 160, height: 120}
