# Paper p05 Fig. 6: the map of a sample tour built by (a) PCL ICP on the raw clouds, (b) PCL ICP on the
# Manhattan-de-rotated clouds and (c) the paper's label-constrained ICP, plus (d) PCL point-to-plane
# ICP (beyond the paper). The figure is qualitative ("the unconstrained ICP shows an angular drift",
# (c) "almost rectangular maps"); the numbers are ours: heading (yaw) drift against the distance
# travelled, ATE / RPE, ICP iterations per frame, the map's top-down RMS distance to the true walls and
# furniture, and a top-down map PNG per method (5 cm cells, colour by label).
# Protocol (all four, as the paper's Sec. III-C): frame to map against a 2.5 cm OctoMap map, each
# frame started from the previous pose, no motion model, at most 20 iterations
# (methods/p05_manhattan/manhattan_mapper.h); the methods' unstated parameters are their documented
# defaults (methods/p05_manhattan/README.md).
id: p05_fig6
title: "p05 Fig. 6: map heading drift, PCL ICP raw / de-rotated vs label-constrained ICP (+ point to plane)"
task: sequence_odometry
paper:
  citation: "S. Olufs, M. Vincze (2011): semantic mapping of Manhattan-like structure with a Kinect (the title is not in the supplied text; working title in papers/notes/p05)"
  source: "Fig. 6 and Sec. IV text (qualitative: no printed numbers)"
stand_in_note: >-
  The paper's sample tour (193 processed frames, ~30 s, "after 32m") and its 7 lab tours (3 Manhattan,
  4 quasi-Manhattan) are replaced by Kinect v1 tours rendered by OSMesa through procedural buildings
  (furnished rooms off a corridor) with the Nguyen 2012 noise model out to 7 m; the camera at 1.2 m,
  pitched 10 degrees down, at 25 Hz with every 4th frame processed. At full size 3 Manhattan tours
  (every wall axis-aligned) and 4 quasi-Manhattan ones (cross walls 5, 10, 15 and 20 degrees off
  square to the corridor, issue 21's range), the claims decided on each kind apart; the default size
  runs two Manhattan tours, the quasi ones run in the nightly p05_fig6_quasi (fig6_quasi.yaml). The
  truth is the exact rendered pose.
seed: 6
# Full size, as written: the sample tour (772 poses at 25 Hz = 193 processed frames, 31 s at 1 m/s:
# the paper's "after 30s (Frame 193)" and "after 32m") and two more Manhattan tours of 772 poses at
# 0.5 m/s (the middle of the paper's 0.3-1 m/s), and four quasi-Manhattan tours of 772 poses at
# 0.5 m/s (fig8.yaml's), at the Kinect's native 640 x 480.
sequences:
  - name: sample_tour
    building: {num_floors: 1, cells_x: 4, cells_y: 3}
    building_seed: 21
    route: {speed_mps: 1.0, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}
    frames: 772
  - name: office_tour
    building: {num_floors: 1, cells_x: 4, cells_y: 3}
    building_seed: 31
    route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}
    frames: 772
  - name: long_tour
    building: {num_floors: 1, cells_x: 6, cells_y: 3}
    building_seed: 22
    route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}
    frames: 772
  - name: quasi_05deg
    building: {num_floors: 1, cells_x: 4, cells_y: 3, cross_wall_angle_deg: 85}
    building_seed: 23
    route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}
    frames: 772
  - name: quasi_10deg
    building: {num_floors: 1, cells_x: 6, cells_y: 3, cross_wall_angle_deg: 80}
    building_seed: 24
    route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}
    frames: 772
  - name: quasi_15deg
    building: {num_floors: 1, cells_x: 4, cells_y: 3, cross_wall_angle_deg: 75}
    building_seed: 25
    route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}
    frames: 772
  - name: quasi_20deg
    building: {num_floors: 1, cells_x: 6, cells_y: 3, cross_wall_angle_deg: 70}
    building_seed: 26
    route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}
    frames: 772
frame_step: 4
camera: {width: 640, height: 480}
noise: {model: kinect, max_range_m: 7.0}
rpe: {delta_s: 1.0}
plots: {size_px: 640, error_samples: 50}
methods:
  - {name: p05_pcl_icp_raw, label: a_pcl_icp_raw}
  - {name: p05_pcl_icp_derotated, label: b_pcl_icp_derotated}
  - {name: p05_constrained_icp_mapper, label: c_constrained_icp}
  - {name: p05_pcl_point_to_plane, label: d_point_to_plane}
# Decided on the Manhattan tours (Fig. 6's sample tour and its "almost rectangular maps"); the quasi
# tours' claim apart (reported where the size runs them).
claims:
  - id: fig6_constrained_drifts_less
    statement: "Fig. 6 / Sec. IV: the geometric-constrained ICP has a much smaller angular drift than standard PCL ICP (Manhattan tours)"
    better: c_constrained_icp
    than: [a_pcl_icp_raw, b_pcl_icp_derotated]
    tours: manhattan
  - id: fig6_constrained_drifts_less_quasi
    statement: "Fig. 6 / Sec. IV: the geometric-constrained ICP has a much smaller angular drift than standard PCL ICP (quasi-Manhattan tours)"
    better: c_constrained_icp
    than: [a_pcl_icp_raw, b_pcl_icp_derotated]
    tours: quasi
tolerances: {}
timing_noise_ratio: 1.5
# CI smoke test: seconds; 24 poses (6 processed frames) of the sample tour at 80 x 60.
quick:
  sequences:
    - {name: sample_tour, building: {num_floors: 1, cells_x: 4, cells_y: 3}, building_seed: 21,
       route: {speed_mps: 1.0, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 24}
  camera: {width: 80, height: 60}
  plots: {size_px: 320, error_samples: 10}
# Size `default` (scripts/run.sh; p05's share of the default suite, 70 s with Fig. 3's and Fig. 8's 40 s idle):
# the first 480 poses of the sample tour (120 of its 193 processed frames, 18 m) and 320 of the office tour
# (80 frames, 6 m), one trial per core, at 80 x 60; one sample per (tour, method): the claims' intervals are over
# the two tours. Measured idle: 23 s wall, 32 CPU-s.
default:
  sequences:
    - {name: sample_tour, building: {num_floors: 1, cells_x: 4, cells_y: 3}, building_seed: 21,
       route: {speed_mps: 1.0, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 480}
    - {name: office_tour, building: {num_floors: 1, cells_x: 4, cells_y: 3}, building_seed: 31,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 320}
  camera: {width: 80, height: 60}
