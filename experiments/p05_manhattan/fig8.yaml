# Paper p05 Fig. 8: the mean error of the dominant Manhattan frame against a fixed number of random
# hypotheses K (Sec. III-A: three pixels A, B1, B2 per hypothesis) for RANSAC, MSAC and the paper's
# MSAC variant, all scoring the same sample sequence of the same normals (integral-image normals of the
# noisy depth, methods/p05_manhattan/normals.h), every 4th frame of Kinect tours through procedural
# buildings, 5 sample sequences (seeds) per frame. Error: min over the 24 cube symmetries of the
# rotation angle between the estimate and the true frame (the buildings' walls are axis-aligned), with
# its roll / pitch / yaw-mod-90 parts and the share of samples within 2 degrees.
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
  OSMesa through procedural buildings (furnished rooms off a corridor, every wall axis-aligned: the
  "Manhattan" tours only, no quasi-Manhattan walls or off-axis boxes yet) with the Nguyen 2012 noise
  model out to 7 m; the camera at 1.2 m, pitched 10 degrees down, at 0.5 m/s and 25 Hz, every 4th
  frame processed. The truth is the exact rendered pose.
seed: 5
# Full size, as written: two tours of 772 poses (193 processed frames, the paper's sample tour of
# ~30 s) at the Kinect's native 640 x 480.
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
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes": <= 60 s on 2
# cores): both tours' first 192 poses (48 processed frames each, one trial per core) at 320 x 240,
# 5 seeds (measured: 96 poses each take 15 s).
default:
  sequences:
    - {name: office_tour, building: {num_floors: 1, cells_x: 4, cells_y: 3}, building_seed: 21,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 192}
    - {name: long_tour, building: {num_floors: 1, cells_x: 6, cells_y: 3}, building_seed: 22,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 192}
  camera: {width: 320, height: 240}
