# Paper p05 Fig. 8: the mean error of the dominant Manhattan frame against a fixed number of random
# hypotheses K (Sec. III-A: three pixels A, B1, B2 per hypothesis) for RANSAC, MSAC and the paper's
# MSAC variant, all scoring the same sample sequence of the same normals (integral-image normals of the
# noisy depth, methods/p05_manhattan/normals.h), every 4th frame of Kinect tours through procedural
# buildings, 5 sample sequences (seeds) per frame. Error: min over the 24 cube symmetries of the
# rotation angle between the estimate and the true frame, with its roll / pitch / yaw-mod-90 parts and
# the share of samples within 2 degrees. The true frame is the world's in a Manhattan building (walls
# axis-aligned) and, in a quasi-Manhattan one, each view's dominant frame: the floor and the wall
# direction with most pixels of the render's exact normals (datasets/worlds/dominant_frame.h). The
# paper's Fig. 8 is "for all tours": the headline metrics pool every tour, and a file with both kinds
# also gives the Manhattan and the quasi tours apart (metrics suffixed /manhattan and /quasi).
id: p05_fig8
title: "p05 Fig. 8: Manhattan-frame error vs hypotheses K, RANSAC / MSAC / variant"
task: p05_manhattan
paper:
  citation: "S. Olufs, M. Vincze (2011): semantic mapping of Manhattan-like structure with a Kinect (the title is not in the supplied text; working title in papers/notes/p05)"
  source: "Fig. 8, Sec. IV text (the values are in the text; the figure has no printed numbers)"
  published:
    - {quantity: "Fig. 8 text: RANSAC mean error after 512 iterations", value: 1.25, unit: "deg", metric: "mean_error_deg@K512/ransac",
       why: {kind: stand_in, text: "the paper's truth was an IMU plus hand-labelled yaw on its lab tours, ours the exact pose of rendered tours: compare the scorers' order, not degrees"}}
    - {quantity: "Fig. 8 text: MSAC mean error after 512 iterations", value: 0.77, unit: "deg", metric: "mean_error_deg@K512/msac",
       why: {kind: stand_in, text: "the paper's truth was an IMU plus hand-labelled yaw on its lab tours, ours the exact pose of rendered tours: compare the scorers' order, not degrees"}}
    - {quantity: "Fig. 8 text: variant mean error after 512 iterations", value: 0.12, unit: "deg", metric: "mean_error_deg@K512/variant",
       why: {kind: stand_in, text: "the paper's truth was an IMU plus hand-labelled yaw on its lab tours, ours the exact pose of rendered tours: compare the scorers' order, not degrees"}}
    - {quantity: "Fig. 8 text: iterations until the mean error is 2 deg, RANSAC", value: 384, unit: "hypotheses", metric: "budget_to_2deg/ransac",
       why: {kind: stand_in, text: "read off against the paper's IMU truth on its own tours: compare the order of the three budgets, not their values"}}
    - {quantity: "Fig. 8 text: iterations until the mean error is 2 deg, MSAC", value: 256, unit: "hypotheses", metric: "budget_to_2deg/msac",
       why: {kind: stand_in, text: "read off against the paper's IMU truth on its own tours: compare the order of the three budgets, not their values"}}
    - {quantity: "Fig. 8 text: iterations until the mean error is 2 deg, variant", value: 192, unit: "hypotheses", metric: "budget_to_2deg/variant",
       why: {kind: stand_in, text: "read off against the paper's IMU truth on its own tours: compare the order of the three budgets, not their values"}}
stand_in_note: >-
  The paper's 7 tours (~180 m) through its robotics lab with unaligned boxes, recorded by a Kinect at
  1.2 m with its truth from an IMU and hand-labelled yaw, are replaced by Kinect v1 tours rendered by
  OSMesa through procedural buildings (furnished rooms off a corridor) with the Nguyen 2012 noise
  model out to 7 m; the camera at 1.2 m, pitched 10 degrees down, at 0.5 m/s and 25 Hz, every 4th
  frame processed. At full size 2 Manhattan tours (every wall axis-aligned) and 4 quasi-Manhattan ones
  (cross walls 5, 10, 15 and 20 degrees off square to the corridor, the paper's range; the paper had 3
  and 4); the default size runs the Manhattan tours, the quasi ones run in the nightly
  p05_fig8_quasi (fig8_quasi.yaml). No off-axis boxes here (p05_clutter_sweep). The truth is the
  exact rendered pose: its rotation in a Manhattan building, each view's dominant frame (floor + the
  wall direction with most pixels) in a quasi one.
seed: 5
# Full size, as written: two Manhattan and four quasi-Manhattan tours of 772 poses each (193 processed
# frames, the paper's sample tour of ~30 s) at the Kinect's native 640 x 480.
sequences:
  - name: office_tour
    building: {num_floors: 1, cells_x: 4, cells_y: 3}
    building_seed: 21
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
msac: {threshold_deg: 5, outlier_multiplier: 10}
# Fig. 8's x axis (issue 21: 32 ... 2048 with 192, 384, 768, 1536).
budgets: [32, 64, 128, 192, 256, 384, 512, 768, 1024, 1536, 2048]
scorers: [ransac, msac, variant]
seeds: 5
share_deg: 2.0
tolerances: {}
timing_noise_ratio: 1.5
# CI smoke test: seconds; 3 processed frames of one tour at 80 x 60, 2 seeds.
quick:
  sequences:
    - {name: office_tour, building: {num_floors: 1, cells_x: 4, cells_y: 3}, building_seed: 21,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 12}
  camera: {width: 80, height: 60}
  seeds: 2
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes", p05's 70 s
# share: Fig. 8 28 s of it): the two Manhattan tours' first 192 poses (48 processed frames each, one
# trial per core) at 320 x 240, 5 seeds; the quasi tours do not fit the share and run in the nightly
# p05_fig8_quasi.
default:
  sequences:
    - {name: office_tour, building: {num_floors: 1, cells_x: 4, cells_y: 3}, building_seed: 21,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 192}
    - {name: long_tour, building: {num_floors: 1, cells_x: 6, cells_y: 3}, building_seed: 22,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 192}
  camera: {width: 320, height: 240}
