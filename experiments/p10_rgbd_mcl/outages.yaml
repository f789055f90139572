# Paper p10, issue 24 "Experiments" 3: visual-odometry outages of 0-10 s on the man-portable run (Sec.
# IV: "failures of the VO of less than 3 seconds can be overcome entirely"): the filter propagates by
# Eq. 8 (constant velocity plus noise) through each outage, which starts 20 s into the run; dead
# reckoning on the same odometer (p10_vo_only) beside it. Table I's layout per outage length (the
# "diverged" column is the survivability the paper claims: error > 3 m for 5 s).
id: p10_outages
title: "p10 VO outages 0-10 s on the man-portable run: RMS, max error, divergence"
task: p10_rgbd_mcl
paper:
  citation: "M. Fallon, J. Leonard: Robust 3D Monte Carlo Localization using an RGB-D Camera and a Semantic Building Model"
  source: "Sec. III-B (Eq. 8), Sec. IV"
stand_in_note: >-
  As p10_table1 (experiments/p10_rgbd_mcl/table1.yaml): one procedural office floor rendered with the
  Kinect v1 noise model at 10 Hz, simulated visual odometry at the paper's 0.08 m/s mean velocity error,
  the building's exact planes-only model as the map, errors against the exact truth. The outage is an
  interval of the simulated odometer without readings (the paper's "low levels of feature matching");
  where in a real run FOVIS fails (sharp turns, blur) is not modelled: here at a fixed time.
seed: 10
building: {num_floors: 1, cells_x: 10, cells_y: 3}
building_seed: 7
floor: 0
waypoints: {A: 1, B: 5, C: 7, D: 13, E: 10}
runs:
  - {name: outage_0s, platform: "Man Portable, 0 s outage", path: ECDBCE, frames: 1010,
     route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0}}
  - {name: outage_1s, platform: "Man Portable, 1 s outage", path: ECDBCE, frames: 1010,
     route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0}, vo: {outages: [{start_s: 20.0, end_s: 21.0}]}}
  - {name: outage_2s, platform: "Man Portable, 2 s outage", path: ECDBCE, frames: 1010,
     route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0}, vo: {outages: [{start_s: 20.0, end_s: 22.0}]}}
  - {name: outage_3s, platform: "Man Portable, 3 s outage", path: ECDBCE, frames: 1010,
     route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0}, vo: {outages: [{start_s: 20.0, end_s: 23.0}]}}
  - {name: outage_5s, platform: "Man Portable, 5 s outage", path: ECDBCE, frames: 1010,
     route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0}, vo: {outages: [{start_s: 20.0, end_s: 25.0}]}}
  - {name: outage_10s, platform: "Man Portable, 10 s outage", path: ECDBCE, frames: 1010,
     route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0}, vo: {outages: [{start_s: 20.0, end_s: 30.0}]}}
seeds: 10
camera: {width: 640, height: 480}
initial: {sigma_xy_m: 0.3, sigma_yaw_deg: 10.0}
errors: {within_m: 0.5, divergence_m: 3.0, divergence_s: 5.0, claim_rms_m: 1.0}
plots: {size_px: 640}
methods:
  - {name: p10_mcl_planes}
  - {name: p10_vo_only}
tolerances: {}
timing_noise_ratio: 1.5
# CI smoke test: seconds; 2 seeds of 20 frames at 80 x 60, outages of 0 and 1 s from 0.5 s.
quick:
  seeds: 2
  camera: {width: 80, height: 60}
  runs:
    - {name: outage_0s, platform: "Man Portable, 0 s outage", path: ECDBCE, frames: 20,
       route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0}}
    - {name: outage_1s, platform: "Man Portable, 1 s outage", path: ECDBCE, frames: 20,
       route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0}, vo: {outages: [{start_s: 0.5, end_s: 1.5}]}}
  plots: {size_px: 320}
# Size `default` (criterion: README, "Three sizes": p10's default-suite files share 70 s (110 CPU-s)): 5
# seeds of the run's first 35 s (350 frames: 5 s, the divergence criterion's span, after the longest
# outage ends) at 160 x 120, the outage from 20 s as in the full size. This is the floor: seeds stay
# at 5 because "no divergence" rests on 6 lengths x 5 seeds = 30 trials, already under the floor of 39
# (95 % Wilson half-width <= 15 points), and the run must hold the longest outage and 5 s after it.
# Measured (2026-12-25, a machine at load 3-7 on 2 cores): 35 CPU-s, 29 s wall.
default:
  seeds: 5
  camera: {width: 160, height: 120}
  runs:
    - {name: outage_0s, platform: "Man Portable, 0 s outage", path: ECDBCE, frames: 350,
       route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0}}
    - {name: outage_1s, platform: "Man Portable, 1 s outage", path: ECDBCE, frames: 350,
       route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0}, vo: {outages: [{start_s: 20.0, end_s: 21.0}]}}
    - {name: outage_2s, platform: "Man Portable, 2 s outage", path: ECDBCE, frames: 350,
       route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0}, vo: {outages: [{start_s: 20.0, end_s: 22.0}]}}
    - {name: outage_3s, platform: "Man Portable, 3 s outage", path: ECDBCE, frames: 350,
       route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0}, vo: {outages: [{start_s: 20.0, end_s: 23.0}]}}
    - {name: outage_5s, platform: "Man Portable, 5 s outage", path: ECDBCE, frames: 350,
       route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0}, vo: {outages: [{start_s: 20.0, end_s: 25.0}]}}
    - {name: outage_10s, platform: "Man Portable, 10 s outage", path: ECDBCE, frames: 350,
       route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0}, vo: {outages: [{start_s: 20.0, end_s: 30.0}]}}
