# Sanity experiment of issue 14 ("Sanity experiment"): the frame-to-frame GICP odometry baseline
# (methods/baselines/gicp_odometry/) on three Kinect v1 RGB-D sequences rendered through procedural
# buildings: a tour of an office floor, a corridor loop driven twice, and a hand-held walk from the
# corridor into a room. ATE after SE(3) alignment and RPE per frame and per second (the TUM RGB-D
# benchmark's metrics, Sturm et al. 2012), failed frames and the method's time per frame; the
# estimated and true trajectories are TUM files, with a top-down plot per sequence.
# No paper: no published values; the baseline records what the harness measures.
id: sanity_odometry_baseline
title: "Odometry baseline: frame-to-frame PCL GICP on rendered building sequences (ATE, RPE)"
suite: nightly  # a sanity check of the shared pieces, no paper table
task: sequence_odometry
paper:
  citation: "perceptbench sanity check (no paper); metrics of Sturm, Engelhard, Endres, Burgard, Cremers, IROS 2012"
  source: "Issue 14, sanity experiment"
stand_in_note: >-
  Procedural buildings (furnished rooms off a corridor) rendered by OSMesa with the Kinect v1 noise
  model stand in for recorded RGB-D sequences; routes are planned with a robot's clearance and timed
  at 0.4 m/s and 30 Hz, so the motion per frame is smaller and smoother than a hand-held TUM sequence
  except where the hand-held sway and shake are added.
seed: 1
# Full size, as written: 900 frames (30 s at 30 Hz) per sequence at the Kinect's native 640x480.
# Criterion: the length of the TUM benchmark's shorter fr1 sequences (fr1/xyz 30 s, fr1/desk 23 s),
# so a method's drift is measured over the same duration; the routes are cut at 900 frames.
sequences:
  - name: office_floor
    building: {num_floors: 1, cells_x: 6, cells_y: 3}
    building_seed: 11
    floor: 0
    frames: 900
  - name: corridor_loop
    building: {num_floors: 1, cells_x: 4, cells_y: 3}
    building_seed: 12
    floor: 0
    tour_rooms: 3
    route: {loop: true, laps: 2}
    frames: 900
  - name: hand_held_room
    building: {num_floors: 1, cells_x: 4, cells_y: 3}
    building_seed: 13
    floor: 0
    tour_rooms: 2
    route: {hand_held: true, speed_mps: 0.3, sensor_height_m: 1.4, sensor_pitch_deg: 10}
    frames: 900
camera: {width: 640, height: 480}
noise: {model: kinect}
rpe: {delta_s: 1.0}
plots: {size_px: 640, error_samples: 60}
methods:
  - name: pcl_gicp_odometry
tolerances:
  ate_rmse_m/office_floor/pcl_gicp_odometry: 0.0
  ate_rmse_m/corridor_loop/pcl_gicp_odometry: 0.0
  ate_rmse_m/hand_held_room/pcl_gicp_odometry: 0.0
timing_noise_ratio: 1.5
# CI smoke test: seconds; 20 frames at 80x60 (RPE per second over 0.5 s: 20 frames are 0.67 s).
quick:
  sequences:
    - {name: office_floor, building: {num_floors: 1, cells_x: 6, cells_y: 3}, building_seed: 11, frames: 20}
    - {name: corridor_loop, building: {num_floors: 1, cells_x: 4, cells_y: 3}, building_seed: 12, tour_rooms: 3,
       route: {loop: true, laps: 2}, frames: 20}
    - {name: hand_held_room, building: {num_floors: 1, cells_x: 4, cells_y: 3}, building_seed: 13, tour_rooms: 2,
       route: {hand_held: true, speed_mps: 0.3, sensor_height_m: 1.4, sensor_pitch_deg: 10}, frames: 20}
  camera: {width: 80, height: 60}
  rpe: {delta_s: 0.5}
  plots: {size_px: 320, error_samples: 20}
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes": <= 60 s on 2
# cores): 150 frames per sequence at 160x120, to be confirmed against the cap by a measured run
# (the quick size, 20 frames at 80x60 for all three, takes 2.6 s).
default:
  sequences:
    - {name: office_floor, building: {num_floors: 1, cells_x: 6, cells_y: 3}, building_seed: 11, frames: 150}
    - {name: corridor_loop, building: {num_floors: 1, cells_x: 4, cells_y: 3}, building_seed: 12, tour_rooms: 3,
       route: {loop: true, laps: 2}, frames: 150}
    - {name: hand_held_room, building: {num_floors: 1, cells_x: 4, cells_y: 3}, building_seed: 13, tour_rooms: 2,
       route: {hand_held: true, speed_mps: 0.3, sensor_height_m: 1.4, sensor_pitch_deg: 10}, frames: 150}
  camera: {width: 160, height: 120}
