# Paper p10, issue 24 "Experiments" 3: the filter's settings one at a time on the push cart's run (its
# path ACDBC, 0.62 m/s), every other setting at the paper's value: particles 10-1000 (Sec. IV: 150;
# "as few as 10 particles are required" in regions of reduced uncertainty); grid points 12 to every
# pixel (Sec. III-C: 160-200); each reading the paper leaves open (yaw noise, infinite plane or
# polygon, sigma_r^2 as variance or standard deviation, which submap, mean or best particle, the
# attitude source); and beta as printed (0.01 on the normal term) vs swapped (0.99). Visual-odometry
# outages and clutter are their own files (outages.yaml, clutter.yaml): they change the data, not
# the filter.
id: p10_sweeps
title: "p10 sweeps: particles, grid points, the unset choices, beta printed vs swapped (push cart run)"
suite: nightly  # a study beyond the paper's own tables (README, "Three sizes")
task: p10_rgbd_mcl
paper:
  citation: "M. Fallon, J. Leonard: Robust 3D Monte Carlo Localization using an RGB-D Camera and a Semantic Building Model"
  source: "Sec. III-C, Sec. IV (the settings of Table I's runs)"
  published:
    - {quantity: "Table I, Push Cart (ACDBC), 2D RMS error, 150 particles (the paper's settings)", value: 0.4306, unit: "m", metric: "rms_2d_m/push_cart/p10_mcl_planes",
       note: "paper: vs LIDAR SLAM on real data; ours vs the exact truth of the rendered run",
       why: {kind: stand_in, text: "a rendered stand-in: another building, path and odometer; the paper's reference (LIDAR SLAM) has its own error"}}
stand_in_note: >-
  As p10_table1 (experiments/p10_rgbd_mcl/table1.yaml): one procedural office floor rendered with the
  Kinect v1 noise model at 10 Hz, simulated visual odometry at the paper's 0.08 m/s mean velocity error,
  the building's exact planes-only model as the map, errors against the exact truth. Here one run (the
  push cart's path) and every method entry is one setting changed from the paper's.
seed: 10
building: {num_floors: 1, cells_x: 10, cells_y: 3}
building_seed: 7
floor: 0
waypoints: {A: 1, B: 5, C: 7, D: 13, E: 10}
runs:
  - {name: push_cart, platform: "Push Cart", path: ACDBC, frames: 1530, route: {speed_mps: 0.62, sensor_height_m: 1.0}}
seeds: 10
camera: {width: 640, height: 480}
initial: {sigma_xy_m: 0.3, sigma_yaw_deg: 10.0}
errors: {within_m: 0.5, divergence_m: 3.0, divergence_s: 5.0, claim_rms_m: 1.0}
plots: {size_px: 640}
methods:
  - {name: p10_mcl_planes}
  - {name: p10_mcl_planes, label: particles_10, params: {particles: 10}}
  - {name: p10_mcl_planes, label: particles_30, params: {particles: 30}}
  - {name: p10_mcl_planes, label: particles_500, params: {particles: 500}}
  - {name: p10_mcl_planes, label: particles_1000, params: {particles: 1000}}
  - {name: p10_mcl_planes, label: grid_4x3, params: {grid_columns: 4, grid_rows: 3}}
  - {name: p10_mcl_planes, label: grid_8x6, params: {grid_columns: 8, grid_rows: 6}}
  - {name: p10_mcl_planes, label: grid_32x24, params: {grid_columns: 32, grid_rows: 24}}
  - {name: p10_mcl_planes, label: grid_80x60, params: {grid_columns: 80, grid_rows: 60}}
  # Every pixel of the frame (640 x 480 at this size).
  - {name: p10_mcl_planes, label: grid_all, params: {grid_columns: 640, grid_rows: 480}}
  # Unset by the paper: no yaw noise (the literal default applies Eq. 3-8's x variances to yaw).
  - {name: p10_mcl_planes, label: yaw_noise_off, params: {motion: {sigma2_yaw: 0, sigma2_yawdot: 0, sigma2_yawdot_failure: 0}}}
  - {name: p10_mcl_planes, label: distance_polygon, params: {likelihood: {distance: polygon}}}
  - {name: p10_mcl_planes, label: sigma_as_std_dev, params: {likelihood: {sigma_reading: std_dev}}}
  - {name: p10_mcl_planes, label: submap_whole_map, params: {submap_radius_m: 0}}
  - {name: p10_mcl_planes, label: estimate_best_particle, params: {estimate: best_particle}}
  - {name: p10_mcl_planes, label: attitude_mount, params: {attitude: mount}}
  # Eq. 10 with beta on the uniform term: 0.99 on the normal.
  - {name: p10_mcl_planes, label: beta_swapped, params: {likelihood: {beta: 0.99}}}
  - {name: p10_vo_only}
tolerances: {}
timing_noise_ratio: 1.5
# CI smoke test: seconds; 2 seeds of 20 frames at 80 x 60, a few entries.
quick:
  seeds: 2
  camera: {width: 80, height: 60}
  runs:
    - {name: push_cart, platform: "Push Cart", path: ACDBC, frames: 20, route: {speed_mps: 0.62, sensor_height_m: 1.0}}
  methods:
    - {name: p10_mcl_planes}
    - {name: p10_mcl_planes, label: particles_10, params: {particles: 10}}
    - {name: p10_mcl_planes, label: beta_swapped, params: {likelihood: {beta: 0.99}}}
    - {name: p10_vo_only}
  plots: {size_px: 320}
# Size `default` (criterion: README, "Three sizes": <= 60 s on 2 cores): 5 seeds of the run's first
# 20 s (200 frames) at 160 x 120; "grid_all" is every pixel at that size (19,200 points), 1000 particles
# and the 80 x 60 grid stay in the full size (each alone costs more than the rest of the file).
default:
  seeds: 5
  camera: {width: 160, height: 120}
  runs:
    - {name: push_cart, platform: "Push Cart", path: ACDBC, frames: 200, route: {speed_mps: 0.62, sensor_height_m: 1.0}}
  methods:
    - {name: p10_mcl_planes}
    - {name: p10_mcl_planes, label: particles_10, params: {particles: 10}}
    - {name: p10_mcl_planes, label: particles_30, params: {particles: 30}}
    - {name: p10_mcl_planes, label: particles_500, params: {particles: 500}}
    - {name: p10_mcl_planes, label: grid_4x3, params: {grid_columns: 4, grid_rows: 3}}
    - {name: p10_mcl_planes, label: grid_8x6, params: {grid_columns: 8, grid_rows: 6}}
    - {name: p10_mcl_planes, label: grid_32x24, params: {grid_columns: 32, grid_rows: 24}}
    - {name: p10_mcl_planes, label: yaw_noise_off, params: {motion: {sigma2_yaw: 0, sigma2_yawdot: 0, sigma2_yawdot_failure: 0}}}
    - {name: p10_mcl_planes, label: distance_polygon, params: {likelihood: {distance: polygon}}}
    - {name: p10_mcl_planes, label: sigma_as_std_dev, params: {likelihood: {sigma_reading: std_dev}}}
    - {name: p10_mcl_planes, label: submap_whole_map, params: {submap_radius_m: 0}}
    - {name: p10_mcl_planes, label: estimate_best_particle, params: {estimate: best_particle}}
    - {name: p10_mcl_planes, label: attitude_mount, params: {attitude: mount}}
    - {name: p10_mcl_planes, label: beta_swapped, params: {likelihood: {beta: 0.99}}}
    - {name: p10_vo_only}
