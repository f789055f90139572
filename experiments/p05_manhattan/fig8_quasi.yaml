# Paper p05 Fig. 8 on its quasi-Manhattan tours (Sec. IV: "Three tours have a Manhattan like
# environment while the other ones represent a quasi Manhattan like environment"): fig8.yaml's protocol
# (three scorers on the same sample sequences of the same integral-image normals, every 4th frame,
# 5 seeds per frame) on four tours through procedural buildings whose cross walls are 5, 10, 15 and
# 20 degrees off square to the corridor walls. The true frame of each view is its dominant frame: the
# floor and the wall direction with most pixels of the render's exact normals
# (datasets/worlds/dominant_frame.h); a view with no wall is not scored (no_wall_frames). The paper
# gives Fig. 8 for all seven tours pooled, not the quasi ones apart: no published number here; fig8.yaml
# holds the comparison (its full size pools all six of our tours).
id: p05_fig8_quasi
title: "p05 Fig. 8, quasi-Manhattan tours: Manhattan-frame error vs hypotheses K against each view's dominant frame"
suite: nightly  # fig8.yaml's quasi tours, which p05's default-suite share cannot hold (README, "Three sizes")
task: p05_manhattan
paper:
  citation: "S. Olufs, M. Vincze (2011): semantic mapping of Manhattan-like structure with a Kinect (the title is not in the supplied text; working title in papers/notes/p05)"
  source: "Fig. 8, Sec. IV text (all tours pooled; the quasi tours are not given apart)"
stand_in_note: >-
  The paper's 4 quasi-Manhattan lab tours (walls "not aligned orthogonally to each other", by how
  much not given; issue 21: 5-20 degrees) with IMU + hand-labelled truth are replaced by 4 Kinect v1
  tours rendered by OSMesa through furnished procedural buildings whose cross walls are sheared 5, 10,
  15 and 20 degrees off square (datasets/worlds BuildingParams::cross_wall_angle_deg 85, 80, 75, 70;
  corridor walls along world x), the Nguyen 2012 noise model out to 7 m, the camera at 1.2 m pitched
  10 degrees down at 0.5 m/s and 25 Hz, every 4th frame processed. The truth of a view is its dominant
  frame from the exact normals (floor + the wall direction with most pixels), not a hand label.
seed: 5
# Full size, as written: fig8.yaml's four quasi tours of 772 poses (193 processed frames each) at the
# Kinect's native 640 x 480.
sequences:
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
# CI smoke test: seconds; 3 processed frames of one quasi tour at 80 x 60, 2 seeds.
quick:
  sequences:
    - {name: quasi_15deg, building: {num_floors: 1, cells_x: 4, cells_y: 3, cross_wall_angle_deg: 75}, building_seed: 25,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 12}
  camera: {width: 80, height: 60}
  seeds: 2
# Size `default` (scripts/nightly.sh; criterion: README, "Three sizes": a nightly file <= 60 s on 2
# cores): the four tours' first 128 poses (32 processed frames each, 128 frames x 5 seeds) at 320 x 240,
# the resolution and seeds of fig8.yaml's default.
default:
  sequences:
    - {name: quasi_05deg, building: {num_floors: 1, cells_x: 4, cells_y: 3, cross_wall_angle_deg: 85}, building_seed: 23,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 128}
    - {name: quasi_10deg, building: {num_floors: 1, cells_x: 6, cells_y: 3, cross_wall_angle_deg: 80}, building_seed: 24,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 128}
    - {name: quasi_15deg, building: {num_floors: 1, cells_x: 4, cells_y: 3, cross_wall_angle_deg: 75}, building_seed: 25,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 128}
    - {name: quasi_20deg, building: {num_floors: 1, cells_x: 6, cells_y: 3, cross_wall_angle_deg: 70}, building_seed: 26,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 128}
  camera: {width: 320, height: 240}
