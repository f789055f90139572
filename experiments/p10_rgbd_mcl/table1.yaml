# Paper p10 Table I: 2D RMS error of RGB-D Monte Carlo localization (150 particles, Eqs. 3-11, the
# planar map) on three platforms' runs through one floor, against the paper's LIDAR-SLAM reference; here
# against the exact truth of the rendered runs, over 10 seeds per run (Kinect noise, odometer noise,
# initial belief and the filter's draws differ; the path does not), with the 95 % interval of the mean,
# the max error, the time within 0.5 m and divergence (> 3 m for 5 s) beside the paper's values. The
# visual-odometry dead reckoning of the same propagation (p10_vo_only) is the row without a map; each
# run is there twice, once per VO substitute (simulated, OpenCV's RGB-D odometry on the frames).
id: p10_table1
title: "p10 Table I: RGB-D MCL 2D RMS error per platform run, 10 seeds, vs exact truth"
task: p10_rgbd_mcl
paper:
  citation: "M. Fallon, J. Leonard: Robust 3D Monte Carlo Localization using an RGB-D Camera and a Semantic Building Model"
  source: "Table I, Sec. IV"
  published:
    - {quantity: "Table I, Man Portable (ECDBCE), 2D RMS error", value: 0.885, unit: "m", metric: "rms_2d_m/man_portable/p10_mcl_planes",
       note: "paper: vs LIDAR SLAM on real data; ours vs the exact truth of the rendered run",
       why: {kind: stand_in, text: "a rendered stand-in: another building, path and odometer; the paper's reference (LIDAR SLAM) has its own error"}}
    - {quantity: "Table I, Push Cart (ACDBC), 2D RMS error", value: 0.4306, unit: "m", metric: "rms_2d_m/push_cart/p10_mcl_planes",
       note: "paper: vs LIDAR SLAM on real data; ours vs the exact truth of the rendered run",
       why: {kind: stand_in, text: "a rendered stand-in: another building, path and odometer; the paper's reference (LIDAR SLAM) has its own error"}}
    - {quantity: "Table I, Quad Rotor (ECDC), 2D RMS error (n/a in the paper: no LIDAR reference)", unit: "m", metric: "rms_2d_m/quad_rotor/p10_mcl_planes"}
    - {quantity: "Table I, Man Portable, duration", value: 101, unit: "s", metric: "duration_s/man_portable/p10_mcl_planes",
       why: {kind: stand_in, text: "our route through the stand-in building, cut at the paper's duration where it is longer"}}
    - {quantity: "Table I, Man Portable, distance", value: 88.07, unit: "m", metric: "distance_m/man_portable/p10_mcl_planes",
       why: {kind: stand_in, text: "our route through the stand-in building at the paper's mean speed"}}
    - {quantity: "Table I, Quad Rotor, duration", value: 48, unit: "s", metric: "duration_s/quad_rotor/p10_mcl_planes",
       why: {kind: stand_in, text: "our route through the stand-in building, cut at the paper's duration where it is longer"}}
    - {quantity: "Table I, Quad Rotor, distance", value: 35, unit: "m", metric: "distance_m/quad_rotor/p10_mcl_planes",
       why: {kind: stand_in, text: "our route through the stand-in building at the paper's mean speed"}}
    - {quantity: "Table I, Push Cart, duration", value: 153, unit: "s", metric: "duration_s/push_cart/p10_mcl_planes",
       why: {kind: stand_in, text: "our route through the stand-in building, cut at the paper's duration where it is longer"}}
    - {quantity: "Table I, Push Cart, distance", value: 95.33, unit: "m", metric: "distance_m/push_cart/p10_mcl_planes",
       why: {kind: stand_in, text: "our route through the stand-in building at the paper's mean speed"}}
stand_in_note: >-
  The paper's runs are real Kinect data on one floor of MIT's Stata Center (~70,000 m^2 over 9 floors),
  localized in a planar map built by its Algorithms 1 and 2 from a mapping pass, and compared with a LIDAR
  SLAM estimate. Ours: one procedural office floor (10 x 3 cells of 4 m: ~40 x 10 m, offices off a 2 m
  corridor, doors, windows, furniture and objects; no atrium), rendered by OSMesa with the Kinect v1 noise
  model (max range 8 m) at 10 Hz along waypoint paths between five rooms named A-E; the map is the
  building's exact planes-only model (walls, floors, ceilings: the furniture and objects are clutter the
  map leaves out, as the paper's does); FOVIS is replaced by simulated visual odometry (the truth's planar
  motion with the paper's 0.08 m/s mean velocity error) with outages on the man-portable run, and in the
  "_rgbd" runs by OpenCV contrib's dense RGB-D odometry (cv::rgbd::RgbdICPOdometry) on the rendered
  frames; the errors
  are against the exact truth of the base. The initial belief (the paper: "assumed known") is a Gaussian
  of 0.3 m and 10 degrees around the true first pose, its mean drawn from it per seed.
seed: 10
building: {num_floors: 1, cells_x: 10, cells_y: 3}
building_seed: 7
floor: 0
# The paper's path letters (its Fig. 2; the text defines none) as five of the floor's 13 rooms (ids
# 1-13, 0 is the corridor), picked so the runs cover the corridor's length; the distances they give
# are in Table I's columns.
waypoints: {A: 1, B: 5, C: 7, D: 13, E: 10}
# Speeds: Table I's distance / duration (0.62, 0.87, 0.73 m/s); frames: Table I's duration at 10 Hz
# (a route longer than that is cut there).
runs:
  - name: man_portable
    platform: "Man Portable"
    path: ECDBCE
    # Head-bob (issue 24: +-3 deg, +-5 cm) as the route's sway at a walking cadence of 2 Hz (no paper
    # value; ~2 steps a second is a normal walk); chest height 1.3 m (the paper gives none).
    route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0,
            sway_frequency_hz: 2.0}
    # "occasional VO failure" (Sec. IV): two outages of 1 s and 2 s, below the 3 s the paper calls
    # survivable (no times given).
    vo: {outages: [{start_s: 20.0, end_s: 21.0}, {start_s: 60.0, end_s: 62.0}]}
    frames: 1010
  - name: quad_rotor
    platform: "Quad Rotor"
    path: ECDC
    # 0.8-2 m high, roll / pitch +-5 deg (issue 24): sway of 0.15 m and 5 deg about 1.4 m at the
    # route's default sway frequency (the route model sways all three axes alike: the height band is
    # narrowed to 1.25-1.55 m because a 0.3 m lateral sway takes the sensor into a wall within the
    # route's 0.35 m clearance).
    route: {speed_mps: 0.73, sensor_height_m: 1.4, hand_held: true, sway_translation_m: 0.15, sway_rotation_deg: 5.0}
    frames: 480
  - name: push_cart
    platform: "Push Cart"
    path: ACDBC
    route: {speed_mps: 0.62, sensor_height_m: 1.0}
    frames: 1530
  # The second VO substitute (issue 24): OpenCV contrib's dense RGB-D odometry (RgbdICPOdometry, the
  # method's default) on the rendered frames themselves (its failures are the outages), on the same
  # three trajectories.
  - {name: man_portable_rgbd, platform: "Man Portable, RGB-D odometry VO", path: ECDBCE, frames: 1010,
     route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0},
     vo_method: {name: opencv_rgbd_odometry}}
  - {name: quad_rotor_rgbd, platform: "Quad Rotor, RGB-D odometry VO", path: ECDC, frames: 480,
     route: {speed_mps: 0.73, sensor_height_m: 1.4, hand_held: true, sway_translation_m: 0.15, sway_rotation_deg: 5.0},
     vo_method: {name: opencv_rgbd_odometry}}
  - {name: push_cart_rgbd, platform: "Push Cart, RGB-D odometry VO", path: ACDBC, frames: 1530,
     route: {speed_mps: 0.62, sensor_height_m: 1.0}, vo_method: {name: opencv_rgbd_odometry}}
seeds: 10
camera: {width: 640, height: 480}
initial: {sigma_xy_m: 0.3, sigma_yaw_deg: 10.0}
errors: {within_m: 0.5, divergence_m: 3.0, divergence_s: 5.0, claim_rms_m: 1.0}
plots: {size_px: 640}
methods:
  - name: p10_mcl_planes
  - name: p10_vo_only
tolerances: {}
timing_noise_ratio: 1.5
# CI smoke test: seconds; 2 seeds, 20 frames (2 s) of each run at 80 x 60 (the RGB-D odometry VO on the
# push cart's run only).
quick:
  seeds: 2
  camera: {width: 80, height: 60}
  runs:
    - {name: man_portable, platform: "Man Portable", path: ECDBCE, frames: 20,
       route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0},
       vo: {outages: [{start_s: 1.0, end_s: 1.3}]}}
    - {name: quad_rotor, platform: "Quad Rotor", path: ECDC, frames: 20,
       route: {speed_mps: 0.73, sensor_height_m: 1.4, hand_held: true, sway_translation_m: 0.15, sway_rotation_deg: 5.0}}
    - {name: push_cart, platform: "Push Cart", path: ACDBC, frames: 20, route: {speed_mps: 0.62, sensor_height_m: 1.0}}
    - {name: push_cart_rgbd, platform: "Push Cart, RGB-D odometry VO", path: ACDBC, frames: 20,
       route: {speed_mps: 0.62, sensor_height_m: 1.0}, vo_method: {name: opencv_rgbd_odometry}}
  plots: {size_px: 320}
# Size `default` (scripts/run.sh; criterion: README, "Three sizes": p10's default-suite files share 70 s
# (110 CPU-s), Table I the most): the first 20 s (200 frames) of each run at 160 x 120, 7 seeds; 45 CPU-s
# (47 s wall on the shared machine of 2026-12-25, load 3-7 on 2 cores; the seeds share each pose's
# render). This is the floor: seeds stay at 7 because "no divergence" is a proportion over the trials, 6
# runs x 7 seeds = 42 >= 39 (95 % Wilson half-width <= 15 points; 6 seeds would be 36); frames stay at
# 200 because a run must be long enough to diverge by the criterion (> 3 m for 5 s): the first 10 s (100
# frames) gave 0 of 42 diverged where 20 s gives 14 of 42 (the RGB-D-odometry man-portable and quad-rotor
# runs reach 3 m only after ~10 s), so a 10 s run cannot test the claim. The filter reads a 16 x 12 grid
# at any size; the floor fit (every 8th pixel) sees a sixteenth of the full size's pixels. The 95 %
# interval of a mean over 7 seeds is ~1.3x as wide as over 10 (t_6 / sqrt(7) vs t_9 / sqrt(10)).
default:
  seeds: 7
  camera: {width: 160, height: 120}
  runs:
    - {name: man_portable, platform: "Man Portable", path: ECDBCE, frames: 200,
       route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0},
       vo: {outages: [{start_s: 15.0, end_s: 16.0}]}}
    - {name: quad_rotor, platform: "Quad Rotor", path: ECDC, frames: 200,
       route: {speed_mps: 0.73, sensor_height_m: 1.4, hand_held: true, sway_translation_m: 0.15, sway_rotation_deg: 5.0}}
    - {name: push_cart, platform: "Push Cart", path: ACDBC, frames: 200, route: {speed_mps: 0.62, sensor_height_m: 1.0}}
    - {name: man_portable_rgbd, platform: "Man Portable, RGB-D odometry VO", path: ECDBCE, frames: 200,
       route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0},
       vo_method: {name: opencv_rgbd_odometry}}
    - {name: quad_rotor_rgbd, platform: "Quad Rotor, RGB-D odometry VO", path: ECDC, frames: 200,
       route: {speed_mps: 0.73, sensor_height_m: 1.4, hand_held: true, sway_translation_m: 0.15, sway_rotation_deg: 5.0},
       vo_method: {name: opencv_rgbd_odometry}}
    - {name: push_cart_rgbd, platform: "Push Cart, RGB-D odometry VO", path: ACDBC, frames: 200,
       route: {speed_mps: 0.62, sensor_height_m: 1.0}, vo_method: {name: opencv_rgbd_odometry}}
